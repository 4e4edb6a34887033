# LAMMPS's own force-style testers (unittest/force-styles of the LAMMPS source
# tree the project builds from), compiled against the cached stock liblammps and
# run on YAML references of the project's styles. The styles reach the testers
# through LAMMPS_PLUGIN_PATH: every LAMMPS instance they create (also after
# `clear`) auto-loads runwaydemplugin.so before the YAML's prerequisites are
# checked. See README.md in this folder for regenerating the references.
set(_fs "${LAMMPS_ROOT_SOURCE}/unittest/force-styles")
if(NOT EXISTS "${_fs}/test_bond_style.cpp")
  message(FATAL_ERROR "runwaydem: ${_fs} has no LAMMPS force-style testers (need the full LAMMPS source tree)")
endif()
find_path(YAML_INCLUDE_DIR yaml.h)
find_library(YAML_LIBRARY yaml)
if(NOT YAML_INCLUDE_DIR OR NOT YAML_LIBRARY)
  message(FATAL_ERROR "runwaydem: libyaml not found (Debian: libyaml-dev; scripts/install-deps.sh installs it)")
endif()

add_library(lammps_style_tests STATIC
  ${_fs}/yaml_writer.cpp ${_fs}/error_stats.cpp ${_fs}/test_config_reader.cpp ${_fs}/test_main.cpp)
target_compile_definitions(lammps_style_tests PRIVATE TEST_INPUT_FOLDER=${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(lammps_style_tests PUBLIC ${_fs} ${LAMMPS_HEADER_DIRS} ${YAML_INCLUDE_DIR})
target_link_libraries(lammps_style_tests PUBLIC LAMMPS::lammps MPI::MPI_CXX GTest::gmock GTest::gtest ${YAML_LIBRARY})
# LAMMPS's own sources: compile them as LAMMPS does, without the project's warnings
target_compile_options(lammps_style_tests PRIVATE -w)

foreach(_prog test_bond_style test_pair_style test_fix_timestep)
  add_executable(lammps_${_prog} ${_fs}/${_prog}.cpp)
  target_link_libraries(lammps_${_prog} PRIVATE lammps_style_tests)
  target_compile_options(lammps_${_prog} PRIVATE -w)
  set_target_properties(lammps_${_prog} PROPERTIES BUILD_RPATH "${LAMMPS_STOCK_DIR}/install/lib")
  add_dependencies(lammps_${_prog} runwaydemplugin)
endforeach()

set(_fs_env "LAMMPS_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins" "OMP_NUM_THREADS=1" "OMP_PROC_BIND=false")
file(GLOB _yamls CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(_yaml ${_yamls})
  get_filename_component(_name ${_yaml} NAME_WE)
  if(_name MATCHES "^bond-(.*)")
    set(_prog lammps_test_bond_style)
    set(_tname "BondStyle:${CMAKE_MATCH_1}")
  elseif(_name MATCHES "^pair-(.*)")
    set(_prog lammps_test_pair_style)
    set(_tname "PairStyle:${CMAKE_MATCH_1}")
  elseif(_name MATCHES "^fix-timestep-(.*)")
    set(_prog lammps_test_fix_timestep)
    set(_tname "FixTimestep:${CMAKE_MATCH_1}")
  else()
    message(FATAL_ERROR "runwaydem: ${_yaml}: name must start with bond-, pair- or fix-timestep-")
  endif()
  add_test(NAME ${_tname} COMMAND ${_prog} ${_yaml} -d ${CMAKE_CURRENT_SOURCE_DIR}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${_tname} PROPERTIES ENVIRONMENT "${_fs_env}" TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "One or more prerequisite styles are not available")
endforeach()
