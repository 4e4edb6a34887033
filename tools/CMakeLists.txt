find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(ZLIB REQUIRED)

# post-processing library: tables, collector, network, LM, GA, surrogate, critical velocity
add_library(runwaydem_post STATIC
  lib/table.cpp lib/mlp.cpp lib/ga.cpp lib/surrogate.cpp lib/surrogate_study.cpp lib/critical.cpp lib/plot.cpp lib/lammps_io.cpp lib/collect.cpp lib/record.cpp lib/analytic.cpp lib/ballistic.cpp lib/stress_strain.cpp lib/calibrate.cpp lib/vdepth.cpp lib/damage.cpp lib/section.cpp lib/resistance.cpp)
target_include_directories(runwaydem_post PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib)
target_link_libraries(runwaydem_post PUBLIC runwaydem_core Eigen3::Eigen nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_options(runwaydem_post PRIVATE -Wall -Wextra)


# one CLI a source file, a thin layer over the library: built into the top of
# the build tree and installed beside lmp
function(runwaydem_tool name source lib)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${lib} CLI11::CLI11)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

runwaydem_tool(dem-params dem_params.cpp runwaydem_core)            # macro -> micro conversion (the same function bond_coeff uses)
runwaydem_tool(dem-surrogate dem_surrogate.cpp runwaydem_post)      # GABP surrogate (train/predict/cv/seeds) and critical velocity
runwaydem_tool(dem-collect dem_collect.cpp runwaydem_post)          # the data set from run folders
runwaydem_tool(dem-stress-strain dem_stress_strain.cpp runwaydem_post)    # peak and modulus of the calibration curves, PNG
runwaydem_tool(dem-calibrate dem_calibrate.cpp runwaydem_post)      # the calibration loop (virtual uniaxial tests until E and fc match)
target_compile_definitions(dem-calibrate PRIVATE RUNWAYDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
runwaydem_tool(dem-vdepth dem_vdepth.cpp runwaydem_post)            # velocity at given tip depths from deceleration histories
runwaydem_tool(dem-damage dem_damage.cpp runwaydem_post)            # the radial extent of a shot's broken bonds
runwaydem_tool(dem-section dem_section.cpp runwaydem_post)          # the section picture (and movie) of a shot
runwaydem_tool(dem-resistance dem_resistance.cpp runwaydem_post)    # the fit sigma = R + N rho v^2 of driven shots (fix projectile drive yes)
