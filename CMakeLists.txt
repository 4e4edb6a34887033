cmake_minimum_required(VERSION 3.16)
project(runwaydem VERSION 0.1.0 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "runwaydem: in-source builds are not allowed; use e.g. cmake -S . -B build")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(RUNWAYDEM_CCACHE_PROGRAM ccache)
if(RUNWAYDEM_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RUNWAYDEM_CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${RUNWAYDEM_CCACHE_PROGRAM})
endif()

option(RUNWAYDEM_BUILD_TESTS "Build the GoogleTest/ctest suite" ON)
option(RUNWAYDEM_SANITIZE "Build the project's styles and tools with AddressSanitizer and UBSan" OFF)
if(RUNWAYDEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/LAMMPSDependency.cmake)

set(MPI_CXX_SKIP_MPICXX TRUE)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# the /omp styles (bond bpm/mohr/omp, pair mohr/contact/omp) use LAMMPS's OPENMP package
find_package(OpenMP REQUIRED COMPONENTS CXX)

# ---------------------------------------------------------------------------
# core library: physics and geometry shared by styles and tools (no LAMMPS)
add_library(runwaydem_core STATIC
  src/material.cpp
  src/projectile_geometry.cpp
  src/projectile_spec.cpp)
target_include_directories(runwaydem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(runwaydem_core PRIVATE -Wall -Wextra)

# ---------------------------------------------------------------------------
# LAMMPS styles, compiled against the stock LAMMPS headers
file(GLOB RUNWAYDEM_STYLE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/pair_styles/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fixes/*.cpp)
add_library(runwaydem_styles OBJECT ${RUNWAYDEM_STYLE_SOURCES})
target_include_directories(runwaydem_styles PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/pair_styles ${CMAKE_CURRENT_SOURCE_DIR}/fixes ${LAMMPS_HEADER_DIRS})
# compile definitions and include dirs of the LAMMPS build (LAMMPS_SMALLBIG, ...), no linking:
# a plugin takes the LAMMPS symbols from the process that loads it
target_compile_definitions(runwaydem_styles PUBLIC
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_COMPILE_DEFINITIONS>)
target_include_directories(runwaydem_styles PUBLIC
  $<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(runwaydem_styles PUBLIC runwaydem_core MPI::MPI_CXX OpenMP::OpenMP_CXX)
set_target_properties(runwaydem_styles PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# the plugin: `plugin load runwaydemplugin.so` in any LAMMPS >= 4Feb2025 built with PLUGIN
add_library(runwaydemplugin MODULE plugin/runwaydem_plugin.cpp $<TARGET_OBJECTS:runwaydem_styles>)
target_link_libraries(runwaydemplugin PRIVATE runwaydem_styles runwaydem_core)
set_target_properties(runwaydemplugin PROPERTIES
  PREFIX "" SUFFIX ".so"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)

# the project's lmp: stock driver that loads the plugin at start-up
add_executable(lmp plugin/lmp_main.cpp)
target_link_libraries(lmp PRIVATE LAMMPS::lammps MPI::MPI_CXX)
target_include_directories(lmp PRIVATE ${LAMMPS_HEADER_DIRS})
# installed, lmp finds liblammps beside the plugin (lib/runwaydem), not in the cache
set_target_properties(lmp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  BUILD_RPATH "${LAMMPS_STOCK_DIR}/install/lib" INSTALL_RPATH "$ORIGIN/../lib/runwaydem")
# the build tree's lmp falls back to the source decks (plugin/lmp_main.cpp: decks_dir)
target_compile_definitions(lmp PRIVATE RUNWAYDEM_SOURCE_DECKS="${CMAKE_SOURCE_DIR}/decks")
add_dependencies(lmp runwaydemplugin)

# wrapper for the stock LAMMPS executable (for plugin tests and comparisons)
file(WRITE ${CMAKE_BINARY_DIR}/lmp_stock
  "#!/bin/sh\n# stock LAMMPS ${LAMMPS_VERSION_STRING}, unmodified, from the runwaydem cache\n"
  "LD_LIBRARY_PATH=\"${LAMMPS_STOCK_DIR}/install/lib\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\" exec \"${LAMMPS_STOCK_LMP}\" \"\$@\"\n")
file(CHMOD ${CMAKE_BINARY_DIR}/lmp_stock
  PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(RUNWAYDEM_STOCK_LMP ${CMAKE_BINARY_DIR}/lmp_stock)

# ---------------------------------------------------------------------------
add_subdirectory(tools)

if(RUNWAYDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# cmake --install build --prefix PREFIX: PREFIX/bin/{lmp,dem-*}, the plugin and
# stock liblammps in PREFIX/lib/runwaydem, the decks and examples in
# PREFIX/share/runwaydem, the docs in PREFIX/share/doc/runwaydem
include(GNUInstallDirs)
install(TARGETS lmp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS runwaydemplugin LIBRARY DESTINATION lib/runwaydem)
install(DIRECTORY ${LAMMPS_STOCK_DIR}/install/lib/ DESTINATION lib/runwaydem
  FILES_MATCHING PATTERN "liblammps*.so*" PATTERN "cmake" EXCLUDE PATTERN "pkgconfig" EXCLUDE)
install(DIRECTORY decks/ DESTINATION ${CMAKE_INSTALL_DATADIR}/runwaydem/decks
  PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/runwaydem/examples)
file(GLOB RUNWAYDEM_DOC_PAGES ${CMAKE_CURRENT_SOURCE_DIR}/doc/*.md)
install(FILES README.md ${RUNWAYDEM_DOC_PAGES} DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY doc/images DESTINATION ${CMAKE_INSTALL_DOCDIR})
