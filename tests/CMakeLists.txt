find_package(GTest REQUIRED)

set(RUNWAYDEM_TEST_ENV
  "LAMMPS_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1" "OMP_NUM_THREADS=1")

# unit tests of the core library (no LAMMPS)
add_executable(test_material test_material.cpp)
target_link_libraries(test_material PRIVATE runwaydem_core GTest::gtest_main)
add_test(NAME material COMMAND test_material)

# in-process LAMMPS tests of the styles (the plugin is loaded via LAMMPS_PLUGIN_PATH)
function(runwaydem_style_test name)
  add_executable(${name} ${ARGN} mpi_gtest_main.cpp)
  target_link_libraries(${name} PRIVATE LAMMPS::lammps MPI::MPI_CXX GTest::gtest runwaydem_core)
  target_include_directories(${name} PRIVATE ${LAMMPS_HEADER_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${LAMMPS_STOCK_DIR}/install/lib")
  add_dependencies(${name} runwaydemplugin)
endfunction()

runwaydem_style_test(test_bond_mohr test_bond_mohr.cpp)
add_test(NAME bond_mohr COMMAND test_bond_mohr)

set_tests_properties(material bond_mohr PROPERTIES ENVIRONMENT "${RUNWAYDEM_TEST_ENV}" TIMEOUT 300)
