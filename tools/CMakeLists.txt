find_package(CLI11 CONFIG REQUIRED)

# dem-params: macro -> micro conversion (the same function bond_coeff uses)
add_executable(dem-params dem_params.cpp)
target_link_libraries(dem-params PRIVATE runwaydem_core CLI11::CLI11)
set_target_properties(dem-params PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS dem-params RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
