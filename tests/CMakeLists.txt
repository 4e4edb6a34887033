find_package(GTest REQUIRED)

set(RUNWAYDEM_TEST_ENV
  "LAMMPS_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1" "OMP_NUM_THREADS=1")

# unit tests of the core library (no LAMMPS)
# a GoogleTest program of a library (no LAMMPS): test_<name>.cpp -> ctest <name>;
# FIXTURES names tests/fixtures, tests/ is on the include path (input_error.h)
function(runwaydem_unit_test name lib)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE ${lib} GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
  add_test(NAME ${name} COMMAND test_${name})
endfunction()
runwaydem_unit_test(material runwaydem_core)
runwaydem_unit_test(projectile_geometry runwaydem_core)
# fix projectile's keywords parsed and checked without LAMMPS
runwaydem_unit_test(projectile_spec runwaydem_core)
# bpm/mohr's failure laws (header-only, no LAMMPS) on hand-computed bonds
runwaydem_unit_test(bond_failure runwaydem_core)
target_include_directories(test_bond_failure PRIVATE ${CMAKE_SOURCE_DIR}/pair_styles)
runwaydem_unit_test(post_numerics runwaydem_post)
runwaydem_unit_test(tool_errors runwaydem_post)
runwaydem_unit_test(lammps_io runwaydem_post)
# the shot record: RESULT lines read into named fields with units
runwaydem_unit_test(record runwaydem_post)
runwaydem_unit_test(section runwaydem_post)
# dem-section on the hand-made run folder: the PNG written, then refused without --force
add_test(NAME dem_section_cli COMMAND sh -c "d=$(mktemp -d) && cp \"$1\"/* \"$d\"/ && \"$0\" \"$d\" --quiet && test -s \"$d/section.png\" && echo wrote; \"$0\" \"$d\" --quiet; echo exit=$?; rm -rf \"$d\""
         ${CMAKE_BINARY_DIR}/dem-section ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/section)
set_tests_properties(dem_section_cli PROPERTIES PASS_REGULAR_EXPRESSION "wrote\n(.|\n)*section.png exists \\(use --force to overwrite it\\)\nexit=2")
runwaydem_unit_test(resistance runwaydem_post)
# dem-resistance on the hand-made driven runs (fixtures/resistance/make_fixtures.py:
# sigma = 100 MPa + 0.3 rho v^2, rho 2400, calibre 0.1 m): the law back from the
# G column, pooled and per window (defaults: 0.2-0.5 m by 0.1 m), the CSV on
# stdout (107.2 MPa at 100 m/s, rho v^2 24 MPa), the summary on stderr
set(_dr ${CMAKE_BINARY_DIR}/dem-resistance)
set(_drf ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/resistance)
add_test(NAME dem_resistance COMMAND sh -c "\"$0\" --density 2400 \"$1/v100\" \"$1/v200\" \"$1/v300\" 2>&1; echo exit=$?" ${_dr} ${_drf})
set_tests_properties(dem_resistance PROPERTIES PASS_REGULAR_EXPRESSION
  "^from_m,to_m,run,velocity_m_s,rho_v2_MPa,sigma_MPa,fit_R_MPa,fit_N,fit_rms_MPa\n0.2,0.3,[^\n]*/v100,100,24,107.2,100,0.3,[^\n]*\n(.|\n)*all,all,[^\n]*/v300,300,216,164.8,100,0.3,(.|\n)*RESULT resistance R_MPa=100 N=0.3 rms_MPa=[^ ]+ velocities=100,200,300 windows=3 from_m=0.2 to_m=0.5\nexit=0\n$")
# -o and --png: the summary on stdout, both files written; again without --force: refused, exit 2
add_test(NAME dem_resistance_out COMMAND sh -c "d=$(mktemp -d) && \"$0\" --density 2400 --from 0.1 --to 0.55 --window 0.15 -o \"$d/r.csv\" --png \"$d/r.png\" \"$1/v100\" \"$1/v300\" && test -s \"$d/r.png\" && head -1 \"$d/r.csv\" && echo wrote; \"$0\" --density 2400 -o \"$d/r.csv\" \"$1/v100\" \"$1/v300\" 2>&1; echo exit=$?; \"$0\" --density 2400 --png \"$d/r.png\" \"$1/v100\" \"$1/v300\" 2>&1; echo exit=$?; rm -rf \"$d\"" ${_dr} ${_drf})
set_tests_properties(dem_resistance_out PROPERTIES PASS_REGULAR_EXPRESSION
  "window\\(s\\) of 0.15 m from 0.1 to 0.55 m\n(.|\n)*RESULT resistance R_MPa=100 N=0.3 rms_MPa=[^ ]+ velocities=100,300 windows=3 from_m=0.1 to_m=0.55\nfrom_m,to_m,run,velocity_m_s,rho_v2_MPa,sigma_MPa,fit_R_MPa,fit_N,fit_rms_MPa\nwrote\ndem-resistance: error: [^\n]*r.csv: exists; not overwritten \\(use --force\\)\nexit=2\ndem-resistance: error: [^\n]*r.png exists \\(use --force to overwrite it\\)\nexit=2\n$")
# the refusals, each named, exit 2, nothing on stdout: a free-flight shot (its
# velocity falls 216.67 -> 167 m/s over 0.2-0.5 m), one velocity, a window not
# positive, a run that never reaches --to, a missing folder, a bad density,
# a --png folder that does not exist, a NaN given
add_test(NAME dem_resistance_bad COMMAND sh -c "\"$0\" --density 2400 \"$1/v100\" \"$1/free250\" 2>&1; echo exit=$?; \"$0\" --density 2400 \"$1/v100\" \"$1/v100\" 2>&1; echo exit=$?; \"$0\" --density 2400 --window 0 \"$1/v100\" \"$1/v200\" 2>&1; echo exit=$?; \"$0\" --density 2400 --to 0.7 \"$1/v100\" \"$1/v200\" 2>&1; echo exit=$?; \"$0\" --density 2400 \"$1/v100\" \"$1/nowhere\" 2>&1; echo exit=$?; \"$0\" --density -1 \"$1/v100\" \"$1/v200\" 2>&1; echo exit=$?; \"$0\" --density 2400 --png /no_such_dir/r.png \"$1/v100\" \"$1/v200\" 2>&1; echo exit=$?; \"$0\" --density 2400 --from nan \"$1/v100\" \"$1/v200\" 2>&1; echo exit=$?; \"$0\" --density 2400 \"$1/v100\" \"$1/free250\" 2>/dev/null | wc -c" ${_dr} ${_drf})
set_tests_properties(dem_resistance_bad PROPERTIES PASS_REGULAR_EXPRESSION
  "^dem-resistance: error: [^\n]*/free250: the axial velocity ranges from 167.00 to 216.67 m/s over the fitted stretch 0.2-0.5 m, more than 1% of its striking velocity 250 m/s: not a driven run \\(fix projectile ... drive yes\\)\nexit=2\ndem-resistance: error: need runs at two different velocities at least: the 2 run\\(s\\) given are all at 100 m/s\nexit=2\ndem-resistance: error: --window 0 m must be positive\nexit=2\ndem-resistance: error: run [^\n]*/v100 never reaches depth 0.7 m \\(its deepest tip depth is 0.6 m\\)\nexit=2\ndem-resistance: error: [^\n]*/nowhere: no such run folder\nexit=2\ndem-resistance: error: --density -1 kg/m\\^3 must be positive\nexit=2\ndem-resistance: error: --png /no_such_dir/r.png: /no_such_dir is not an existing folder\nexit=2\ndem-resistance: error: --from nan m must be positive\nexit=2\n0\n$")
add_test(NAME dem_resistance_help COMMAND ${_dr} --help)
set_tests_properties(dem_resistance_help PROPERTIES PASS_REGULAR_EXPRESSION "driven shots(.|\n)*--density(.|\n)*--from(.|\n)*--to(.|\n)*--window(.|\n)*--png")
runwaydem_unit_test(analytic_ballistic runwaydem_post)
runwaydem_unit_test(surrogate runwaydem_post)
target_compile_definitions(test_surrogate PRIVATE RUNWAYDEM_DATA_DIR="${CMAKE_SOURCE_DIR}/decks/data")
set_tests_properties(surrogate PROPERTIES TIMEOUT 600)

# the styles as a LAMMPS package folder (cmake/lammps-package.sh): each source
# compiles flat with only the stock LAMMPS headers; the core includes no style
add_test(NAME lammps_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_CXX_COMPILER}
          "-I$<JOIN:${LAMMPS_HEADER_DIRS};$<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_INCLUDE_DIRECTORIES>;${MPI_CXX_INCLUDE_DIRS},;-I>"
          "-D$<JOIN:$<TARGET_PROPERTY:LAMMPS::lammps,INTERFACE_COMPILE_DEFINITIONS>,;-D>"
  COMMAND_EXPAND_LISTS)
set_tests_properties(lammps_package PROPERTIES PASS_REGULAR_EXPRESSION "PASS: 7 styles and 2 /omp variants")

# in-process LAMMPS tests of the styles (the plugin is loaded via LAMMPS_PLUGIN_PATH)
function(runwaydem_style_test name)
  add_executable(${name} ${ARGN} mpi_gtest_main.cpp)
  target_link_libraries(${name} PRIVATE LAMMPS::lammps MPI::MPI_CXX GTest::gtest runwaydem_core)
  target_include_directories(${name} PRIVATE ${LAMMPS_HEADER_DIRS} ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${LAMMPS_STOCK_DIR}/install/lib")
  target_compile_definitions(${name} PRIVATE FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
  add_dependencies(${name} runwaydemplugin)
endfunction()

runwaydem_style_test(test_bond_mohr test_bond_mohr.cpp)
add_test(NAME bond_mohr COMMAND test_bond_mohr)
runwaydem_style_test(test_fix_projectile test_fix_projectile.cpp)
add_test(NAME fix_projectile COMMAND test_fix_projectile)

set_tests_properties(material bond_mohr fix_projectile PROPERTIES ENVIRONMENT "${RUNWAYDEM_TEST_ENV}" TIMEOUT 300)

# build-system errors: wrong sha256, missing source, unsupported version
add_test(NAME build_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_build_errors.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(build_errors PROPERTIES TIMEOUT 300)

# the project's lmp registers every style at start-up
add_test(NAME lmp_lists_styles
  COMMAND ${CMAKE_BINARY_DIR}/lmp -log none -in ${CMAKE_CURRENT_SOURCE_DIR}/decks/list_styles.in)
set_tests_properties(lmp_lists_styles PROPERTIES
  PASS_REGULAR_EXPRESSION "bond style plugin bpm/mohr.*pair style plugin mohr/contact.*bond style plugin bpm/mohr/omp.*pair style plugin mohr/contact/omp.*compute style plugin bpm/mohr/broken.*fix style plugin projectile.*fix style plugin restart/forces.*fix style plugin wall/servo.*command style plugin create_bonds/gap"
  FAIL_REGULAR_EXPRESSION "ERROR")

# deck tests: the bonded-beam example with 1 and 2 ranks, and loaded as a plugin into stock LAMMPS
set(_deck_env ${RUNWAYDEM_TEST_ENV})
list(REMOVE_ITEM _deck_env "LAMMPS_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins")
foreach(np 1 2)
  add_test(NAME deck_beam_np${np}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_deck.sh ${np} ${CMAKE_BINARY_DIR}/lmp
            ${CMAKE_SOURCE_DIR}/examples/beam/in.beam ${CMAKE_CURRENT_SOURCE_DIR}/reference/beam.txt 0.01)
  set_tests_properties(deck_beam_np${np} PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 300)
endforeach()
if(NOT RUNWAYDEM_SANITIZE)
  # (an ASan-instrumented plugin cannot load into the uninstrumented stock LAMMPS)
  add_test(NAME deck_beam_stock_plugin
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_deck.sh 1 ${RUNWAYDEM_STOCK_LMP}
            ${CMAKE_CURRENT_SOURCE_DIR}/decks/plugin_wrapper.in ${CMAKE_CURRENT_SOURCE_DIR}/reference/beam.txt 0.01
            -var plugin ${CMAKE_BINARY_DIR}/plugins/runwaydemplugin.so
            -var deck ${CMAKE_SOURCE_DIR}/examples/beam/in.beam)
  set_tests_properties(deck_beam_stock_plugin PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 300)
endif()

# dem-params CLI
add_test(NAME dem_params_values
  COMMAND ${CMAKE_BINARY_DIR}/dem-params -E 30e9 --nu 0.15 --ft 3e6 --fc 23e6 --mu 0.5 -d 0.01 --format csv)
set_tests_properties(dem_params_values PROPERTIES
  PASS_REGULAR_EXPRESSION "0.01,15152288[12][.0-9]*,3293975[67][.0-9]*,6.1666666[0-9]*e-07,112.2757[0-9]*,0.12078825")
add_test(NAME dem_params_bad_nu
  COMMAND ${CMAKE_BINARY_DIR}/dem-params -E 30e9 --nu 0.283 --ft 3e6 --fc 23e6 --mu 0.5 -d 0.01)
set_tests_properties(dem_params_bad_nu PROPERTIES WILL_FAIL TRUE)
add_test(NAME dem_params_bad_nu_message
  COMMAND sh -c "${CMAKE_BINARY_DIR}/dem-params -E 30e9 --nu 0.283 --ft 3e6 --fc 23e6 --mu 0.5 -d 0.01 2>&1; true")
set_tests_properties(dem_params_bad_nu_message PROPERTIES PASS_REGULAR_EXPRESSION "nu = 0.283 .*nu >= 0.2 gives Ks <= 0")
add_test(NAME dem_params_help COMMAND ${CMAKE_BINARY_DIR}/dem-params --help)
set_tests_properties(dem_params_help PROPERTIES PASS_REGULAR_EXPRESSION "Eqs. \\(7\\)-\\(11\\)")

# rank (1, 2, 4) and newton-pair (on/off) invariance of bpm/mohr + mohr/contact
add_test(NAME invariance_ranks_newton
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_invariance.sh ${CMAKE_BINARY_DIR}/lmp
          ${CMAKE_CURRENT_SOURCE_DIR}/decks/invariance.in)
set_tests_properties(invariance_ranks_newton PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# atoms with room for 256 bonds migrate between ranks (the exchange buffer's size)
add_test(NAME exchange_many_bonds
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_exchange.sh ${CMAKE_BINARY_DIR}/lmp
          ${CMAKE_CURRENT_SOURCE_DIR}/decks/exchange.in)
set_tests_properties(exchange_many_bonds PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 300)

# restart mid-run continues the uninterrupted run (bond and contact history included)
foreach(np 1 2)
  add_test(NAME restart_continuation_np${np}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.sh ${np} ${CMAKE_BINARY_DIR}/lmp ${CMAKE_CURRENT_SOURCE_DIR}/decks)
  set_tests_properties(restart_continuation_np${np} PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
endforeach()
# the same when another pair style was defined first (the contact-history fix ID
# must not depend on how many pair styles the writing run created)
add_test(NAME restart_after_other_pair
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.sh 1 ${CMAKE_BINARY_DIR}/lmp ${CMAKE_CURRENT_SOURCE_DIR}/decks
          -var prepair zero)
set_tests_properties(restart_after_other_pair PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# the same with crushing that rises with the confinement: the per-atom
# stresses (fix property/atom) travel in the restart file
add_test(NAME restart_confined_crush
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_restart.sh 2 ${CMAKE_BINARY_DIR}/lmp ${CMAKE_CURRENT_SOURCE_DIR}/decks
          -var contact "crush 1e5 0.2 confine 0.5")
set_tests_properties(restart_confined_crush PROPERTIES ENVIRONMENT "${_deck_env};RESTART_ENERGY_TOL=1e-12" TIMEOUT 600)

# energy conservation of the elastic bonded model (Ks = 0) and drift with shear springs
add_test(NAME energy_conservation
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_energy.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_CURRENT_SOURCE_DIR}/decks/energy.in)
set_tests_properties(energy_conservation PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# fix projectile on a small bonded block: 1/2/4-rank trajectories, restart mid-penetration
add_test(NAME projectile_penetration
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_penetration.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_CURRENT_SOURCE_DIR}/decks/penetration.in)
set_tests_properties(projectile_penetration PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# the projectile example runs and stops at rest
add_test(NAME deck_projectile_np2
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_deck.sh 2 ${CMAKE_BINARY_DIR}/lmp
          ${CMAKE_SOURCE_DIR}/examples/projectile/in.projectile ${CMAKE_CURRENT_SOURCE_DIR}/reference/projectile.txt 0.05)
set_tests_properties(deck_projectile_np2 PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# dem-surrogate CLI: help, and clear errors with non-zero exit on bad input
set(_ds ${CMAKE_BINARY_DIR}/dem-surrogate)
set(_data ${CMAKE_SOURCE_DIR}/decks/data/runway_dop.csv)
add_test(NAME dem_surrogate_help COMMAND ${_ds} --help)
set_tests_properties(dem_surrogate_help PROPERTIES PASS_REGULAR_EXPRESSION "train.*predict.*cv.*seeds.*critical")
foreach(case
    "missing_file|train --data /nonexistent.csv --model x.json|File does not exist: /nonexistent.csv"
    "bad_column|train --data ${_data} --output dop --model x.json|no column 'dop' \\(columns: run, mass_kg"
    "empty_data|train --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --model x.json|empty.csv: no data rows"
    "short_row|train --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/short_row.csv --model x.json|short_row.csv:3: 2 fields, the header has 4"
    "bad_criterion|critical --model ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --criterion nose|criterion: nose not in"
    "bad_model|predict --model ${_data} --x 1 2 3|runway_dop.csv: not JSON"
    "predict_nothing|predict --model ${_data}|predict needs --x values or --data"
    "bad_role|train --data ${_data} --velocity-input v_strike --model x.json|--velocity-input v_strike: not among --inputs mass_kg,slab_thickness_m,striking_velocity_m_s")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 args)
  list(GET parts 2 regex)
  separate_arguments(args)
  add_test(NAME dem_surrogate_${name} COMMAND sh -c "cd \"$0\" && exe=\"$1\" && shift && \"$exe\" \"$@\" 2>&1; echo exit=$?" ${CMAKE_CURRENT_BINARY_DIR} ${_ds} ${args})
  set_tests_properties(dem_surrogate_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}(.|\n)*exit=[1-9]")
endforeach()

# dem-collect on fixture run folders (text and gzip readers are unit-tested in lammps_io)
set(_dc ${CMAKE_BINARY_DIR}/dem-collect)
set(_runs ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/runs)
add_test(NAME dem_collect_rows COMMAND ${_dc} --quiet ${_runs}/run_a ${_runs}/run_b)
set_tests_properties(dem_collect_rows PROPERTIES PASS_REGULAR_EXPRESSION
  "run,mass_kg,striking_velocity_m_s,slab_thickness_m,dop_m,residual_velocity_m_s,peak_deceleration_G,broken_tension,broken_shear,com_depth_m,perforated,bottomed,ndrc_dop_m,forrestal_dop_m,young_dop_m,crater\n[^\n]*run_a,13,250,0.3,0.41,120.5,3500.25,nan,nan,nan,nan,nan,0.327[0-9]*,0.330[0-9]*,0.565[0-9]*,bulge\n[^\n]*run_b,9,200,0.4,0.27,nan,nan,2,1,nan,nan,nan,0.192[0-9]*,0.190[0-9]*,0.319[0-9]*,hidden")
# the plotted curve of run_a with a 7 us moving average (3.5 us either side):
# t = 0: (0 + 120.5) / 2; 3 us: (0 + 120.5 + 3500.25) / 3; 6 us: (120.5 +
# 3500.25 + 2800) / 3; 9 us: (3500.25 + 2800) / 2
add_test(NAME dem_collect_decel_csv COMMAND sh -c "\"$0\" --quiet --force --decel-smooth 0.007 --decel-csv \"$2/decel_a.csv\" -o \"$2/rows_a.csv\" \"$1\" && cat \"$2/decel_a.csv\""
  ${_dc} ${_runs}/run_a ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(dem_collect_decel_csv PROPERTIES PASS_REGULAR_EXPRESSION
  "^run,time_ms,deceleration_G\n[^\n]*run_a,0,60.25\n[^\n]*run_a,0.003,1206.916667\n[^\n]*run_a,0.006,2140.25\n[^\n]*run_a,0.009,3150.125\n$")
# run_named: run_a with the decks' column names (v_shot_decel_g, ...:
# fix projectile ... variables shot) in its history and log: the same row and curve
add_test(NAME dem_collect_named COMMAND sh -c "\"$0\" --quiet --force --decel-smooth 0.007 --decel-csv \"$2/decel_named.csv\" -o \"$2/rows_named.csv\" \"$1\" && cat \"$2/rows_named.csv\" \"$2/decel_named.csv\""
  ${_dc} ${_runs}/run_named ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(dem_collect_named PROPERTIES PASS_REGULAR_EXPRESSION
  "\n[^\n]*run_named,13,250,0.3,0.41,120.5,3500.25,nan,nan,nan,nan,nan,0.327[0-9]*,0.330[0-9]*,0.565[0-9]*,bulge\nrun,time_ms,deceleration_G\n[^\n]*run_named,0,60.25\n[^\n]*run_named,0.003,1206.916667\n[^\n]*run_named,0.006,2140.25\n[^\n]*run_named,0.009,3150.125\n$")
add_test(NAME dem_collect_help COMMAND ${_dc} --help)
set_tests_properties(dem_collect_help PROPERTIES PASS_REGULAR_EXPRESSION "one CSV row per run folder")
foreach(case
    "truncated|${_runs}/run_truncated|run_truncated/log.lammps: truncated: the thermo block starting at line 4"
    "noresult|${_runs}/run_noresult|run_noresult/log.lammps: no RESULT line"
    "missing|${_runs}/run_missing|run_missing: no log.lammps"
    "bad_column|--decel-column f_x[8] ${_runs}/run_a|deceleration.txt: no column 'f_x\\[8\\]'"
    "bad_smooth|--decel-smooth -0.5 ${_runs}/run_a|--decel-smooth -0.5 ms: the window must be >= 0")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 args)
  list(GET parts 2 regex)
  separate_arguments(args)
  add_test(NAME dem_collect_${name} COMMAND sh -c "exe=\"$0\" && \"$exe\" --quiet \"$@\" 2>&1; echo exit=$?" ${_dc} ${args})
  set_tests_properties(dem_collect_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}(.|\n)*exit=[1-9]")
endforeach()
# a model trained on the shipped table, then predict with the wrong number of
# inputs and critical with a projectile that cannot be built: each refused by
# name; critical over a range above the 20 cm slab's critical velocity and one
# below the 40 cm slab's: each case marked '< vmin' / '> vmax', with a note
# and the CSV's range column
add_test(NAME dem_surrogate_model_refusals
  COMMAND sh -c "d=$(mktemp -d) && m=\"$d/model.json\" && \"$0\" train --data \"$1\" --model \"$m\" > /dev/null && \"$0\" predict --model \"$m\" --x 9 0.3 2>&1; echo exit=$?; \"$0\" critical --model \"$m\" --crh 0.1 2>&1; echo exit=$?; \"$0\" critical --model \"$m\" --masses 13 --slabs 0.2 --vmin 300 --vmax 320 --csv \"$d/c.csv\" && cat \"$d/c.csv\" && \"$0\" critical --model \"$m\" --masses 9 --slabs 0.4 --vmin 150 --vmax 160; rm -rf \"$d\""
          ${_ds} ${_data})
set_tests_properties(dem_surrogate_model_refusals PROPERTIES PASS_REGULAR_EXPRESSION
  "--x needs 3 values \\(mass_kg slab_thickness_m striking_velocity_m_s\\), got 2\nexit=[1-9](.|\n)*projectile: ogive CRH 0.1 must be >= 0.5 \\(0.5 is a hemisphere\\)\nexit=[1-9]\n(.|\n)*13 +0.2 +0.4676 +< 300 +300.000 +- +- \\(0/1\\)(.|\n)*1 case\\(s\\) marked '< 300' reach the target DOP already at vmin(.|\n)*ndrc_degen_perforation_m_s,range\n13,0.2,com,0.467622,nan,300,0,nan,nan,0,93.7516,below_vmin\n(.|\n)*9 +0.4 +0.6676 +> 160 (.|\n)*1 case\\(s\\) marked '> 160' stay short of the target DOP up to vmax")
add_test(NAME dem_surrogate_text_column
  COMMAND sh -c "\"$0\" train --data \"$1\" --output crater --model /dev/null 2>&1; echo exit=$?" ${_ds}
          ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/dataset_text.csv)
set_tests_properties(dem_surrogate_text_column PROPERTIES PASS_REGULAR_EXPRESSION "column 'crater' is not numeric \\(line 2: 'bulge'\\)(.|\n)*exit=[1-9]")
add_test(NAME dem_surrogate_ballistic COMMAND ${_ds} ballistic --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/residual.csv --bootstrap 100)
set_tests_properties(dem_surrogate_ballistic PROPERTIES PASS_REGULAR_EXPRESSION
  "mass_kg 9, slab_thickness_m 0.3: Vbl = 240.0 m/s(.|\n)*mass_kg 13, slab_thickness_m 0.3: Vbl = 210.0 m/s")
add_test(NAME dem_surrogate_ballistic_few COMMAND ${_ds} ballistic --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/residual_few.csv --bootstrap 100)
set_tests_properties(dem_surrogate_ballistic_few PROPERTIES PASS_REGULAR_EXPRESSION
  "slab_thickness_m 0.3: Vbl = 225.0 m/s \\[225.0, 225.0\\] \\([0-9]+ fits\\), a = 0.600, p = 2.00 \\(held: 2 perforating velocities\\)(.|\n)*data bracket \\(222, 230\\](.|\n)*slab_thickness_m 0.4: Recht-Ipson fit with p held needs 2 perforating shots at different velocities, got 1: Vbl lies in \\(260, 290\\]")
# the paper comparison of a sweep: the nine runs with the rate law against the 52-row design.
# Row 3 (13 kg, 200 m/s, 30 cm) held in both: (0.660569 - 0.622) / 0.622 = +6.2%;
# row 2 perforated in both (paper 3.486 > 0.2 + 0.48), no DOP error; row 1 not run
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME runway_compare_paper COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/decks/runway/compare_paper.py
    ${CMAKE_SOURCE_DIR}/doc/data/runway/sweep52_design.csv ${CMAKE_SOURCE_DIR}/doc/data/runway/cases_nine.csv)
  set_tests_properties(runway_compare_paper PROPERTIES PASS_REGULAR_EXPRESSION
    "\n1,13,200,0.15,4.612,1,,,,,,,\n2,13,200,0.2,3.486,1,0.710,1,1,62.4,,1,[^\n]*\n3,13,200,0.3,0.622,0,0.661,0,0,0.0,6.2,1,")
  add_test(NAME runway_compare_paper_usage COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/decks/runway/compare_paper.py
    ${CMAKE_SOURCE_DIR}/doc/data/runway/sweep52_design.csv)
  set_tests_properties(runway_compare_paper_usage PROPERTIES PASS_REGULAR_EXPRESSION
    "compare_paper.py: error: need DESIGN.csv and at least one RUNS.csv")
  add_test(NAME runway_compare_paper_missing COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/decks/runway/compare_paper.py
    ${CMAKE_SOURCE_DIR}/doc/data/runway/sweep52_design.csv no_such_runs.csv)
  set_tests_properties(runway_compare_paper_missing PROPERTIES PASS_REGULAR_EXPRESSION
    "compare_paper.py: error: no_such_runs.csv: ")
endif()
# dem-damage on the hand-made dump local (its library is unit-tested in
# test_lammps_io): 10 bonds at r = 0.01 ... 0.10 m from the axis (0.3, 0.3) in
# two frames and an ejected one above ztop (r 0.5 m): r50 = the 5th radius, r90
# the 9th, r95 = r99 the 10th; 4 / 6 in the bins; without --ztop the 11th counts
set(_dd ${CMAKE_BINARY_DIR}/dem-damage)
set(_ddf ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/damage_broken.dump)
add_test(NAME dem_damage COMMAND ${_dd} --axis 0.3,0.3 --ztop 1.5 --bins 0,0.045,0.2 ${_ddf})
set_tests_properties(dem_damage PROPERTIES PASS_REGULAR_EXPRESSION
  "file,broken,r50_m,r90_m,r95_m,r99_m,n_0-0.045,n_0.045-0.2\n[^\n]*damage_broken.dump,10,0.0500,0.0900,0.1000,0.1000,4,6\n")
add_test(NAME dem_damage_noztop COMMAND ${_dd} --axis 0.3,0.3 --bins 0,0.045,0.2,0.6 ${_ddf})
set_tests_properties(dem_damage_noztop PROPERTIES PASS_REGULAR_EXPRESSION
  "damage_broken.dump,11,0.0600,0.1000,0.5000,0.5000,4,6,1\n")
add_test(NAME dem_damage_bad COMMAND sh -c "\"$0\" --axis 0.3 \"$1\" 2>&1; \"$0\" --axis 0,0 --bins 0.2,0.1 \"$1\" 2>&1; \"$0\" --axis 0,0 --ztop 0.5 \"$1\" 2>&1; \"$0\" --axis 0,0 --ztop nan \"$1\" 2>&1; \"$0\" --axis 0,0 \"$1\" no_such.dump 2>&1; t=$(mktemp); printf 'ITEM: TIMESTEP\\n1\\nITEM: NUMBER OF ENTRIES\\n1\\nITEM: BOX BOUNDS mm mm mm\\n0 1\\n0 1\\n0 1\\nITEM: ENTRIES time x y z\\n1 2 3\\n' > $t; \"$0\" --axis 0,0 $t 2>&1; echo rc=$?; f=$(mktemp); echo mine > $f; \"$0\" --axis 0,0 -o $f \"$1\" 2>&1; cat $f; rm -f $t $f"
  ${_dd} ${_ddf})
set_tests_properties(dem_damage_bad PROPERTIES PASS_REGULAR_EXPRESSION
  "--axis '0.3': give X,Y \\(two numbers(.|\n)*--bins '0.2,0.1': need at least two increasing radii(.|\n)*damage_broken.dump: no broken bond at or below --ztop 0.5 m\ndem-damage: error: --ztop is not a number\n(.|\n)*no_such.dump(.|\n)*:10: 3 values, expected 4\nrc=2\n(.|\n)*exists; not overwritten(.|\n)*mine\n$")
add_test(NAME dem_damage_names COMMAND sh -c "\"$0\" --axis 0.3,0.3 --ztop 1.5 --bins 0,0.2 --name 'a,b' --name plain \"$1\" \"$1\" 2>/dev/null; \"$0\" --axis 0.3,0.3 --name one \"$1\" \"$1\" 2>&1; echo rc=$?"
  ${_dd} ${_ddf})
set_tests_properties(dem_damage_names PROPERTIES PASS_REGULAR_EXPRESSION
  "^file,broken,r50_m,r90_m,r95_m,r99_m,n_0-0.2\n\"a,b\",10,0.0500,0.0900,0.1000,0.1000,10\nplain,10,0.0500,0.0900,0.1000,0.1000,10\n(.|\n)*--name given 1 times for 2 files \\(give none or one per file\\)\nrc=2\n$")
add_test(NAME dem_damage_help COMMAND ${_dd} --help)
set_tests_properties(dem_damage_help PROPERTIES PASS_REGULAR_EXPRESSION "--axis(.|\n)*--ztop(.|\n)*--bins")

# dem-vdepth on the hand-made history (the interpolation itself is unit-tested
# in lammps_io): 0.2 m lies halfway between (0.10, 180) and (0.30, 140) -> 160;
# 0.35 m first reached at the 4th line (100; the rebound to 0.34 and back to
# 0.36 does not count again); 0.5 m never reached -> empty; DOP 0.36
set(_dv ${CMAKE_BINARY_DIR}/dem-vdepth)
add_test(NAME dem_vdepth COMMAND ${_dv} --depths 0,0.2,0.35,0.5 --name row ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt)
set_tests_properties(dem_vdepth PROPERTIES PASS_REGULAR_EXPRESSION
  "^run,dop_m,v_at_0,v_at_0.2,v_at_0.35,v_at_0.5\nrow,0.36,200.00,160.00,100.00,\n$")
# the same history with the decks' column names (v_shot_tip_depth,
# v_shot_velocity: fix projectile ... variables shot) gives the same row; an
# explicit --depth-column of one name reads only it
add_test(NAME dem_vdepth_named COMMAND sh -c "\"$0\" --depths 0,0.2,0.35,0.5 --name row \"$1\"; \"$0\" --depths 0.2 --depth-column 'f_shot[5]' \"$1\" 2>&1; echo rc=$?"
  ${_dv} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel_named.txt)
set_tests_properties(dem_vdepth_named PROPERTIES PASS_REGULAR_EXPRESSION
  "^run,dop_m,v_at_0,v_at_0.2,v_at_0.35,v_at_0.5\nrow,0.36,200.00,160.00,100.00,\ndem-vdepth: error: [^\n]*vdepth_decel_named.txt: no column 'f_shot\\[5\\]' \\(columns: TimeStep, v_shot_time, v_shot_tip_depth, v_shot_velocity, v_shot_decel_g\\)\nrc=2\n$")
# bad input: the message names the file, line and value, the exit status is
# not 0 and nothing reaches stdout (every file is read before the CSV is written)
add_test(NAME dem_vdepth_bad COMMAND sh -c "\"$0\" --depths 0.1 \"$1\" \"$2\" 2>/dev/null | wc -c; \"$0\" --depths 0.1 \"$1\" \"$2\" 2>&1 >/dev/null; echo rc=$?"
  ${_dv} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_bad.txt)
set_tests_properties(dem_vdepth_bad PROPERTIES PASS_REGULAR_EXPRESSION
  "^0\ndem-vdepth: error: [^\n]*vdepth_bad.txt:4: column 'f_shot\\[5\\]' value '0.1x' is not a number\nrc=2\n$")
# -o: a file that exists is kept (its text unchanged) unless --force
add_test(NAME dem_vdepth_out COMMAND sh -c "f=$(mktemp) && echo mine > \"$f\" && \"$0\" --depths 0.2 -o \"$f\" \"$1\" 2>&1; echo rc=$?; cat \"$f\"; \"$0\" --depths 0.2 -o \"$f\" --force \"$1\" && cat \"$f\"; rm -f \"$f\""
  ${_dv} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt)
set_tests_properties(dem_vdepth_out PROPERTIES PASS_REGULAR_EXPRESSION
  "exists; not overwritten .use --force.\nrc=2\nmine\nrun,dop_m,v_at_0.2\n[^\n]*vdepth_decel.txt,0.36,160.00\n$")
add_test(NAME dem_vdepth_help COMMAND ${_dv} --help)
set_tests_properties(dem_vdepth_help PROPERTIES PASS_REGULAR_EXPRESSION "tip first reaches given depths(.|\n)*--depths")
add_test(NAME dem_vdepth_negative COMMAND sh -c "\"$0\" --depths 0.1,-1 \"$1\" 2>&1; echo rc=$?"
  ${_dv} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt)
set_tests_properties(dem_vdepth_negative PROPERTIES PASS_REGULAR_EXPRESSION "--depths: depth -1 m is negative\nrc=2\n$")
add_test(NAME dem_vdepth_names COMMAND sh -c "\"$0\" --name a --name b --depths 0.1 \"$1\" 2>&1; echo rc=$?"
  ${_dv} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt)
set_tests_properties(dem_vdepth_names PROPERTIES PASS_REGULAR_EXPRESSION
  "--name given 2 times for 1 files .give none or one per file.\nrc=2\n$")
# --resistance by hand (A = 1 m^2, m 1 kg, rho 2): 0-0.1 m 200 -> 180 m/s: sigma
# (40000 - 32400) / 0.2 = 0.038 MPa at rho vbar^2 0.0724 MPa; 0.1-0.3 m
# 180 -> 140 m/s: 0.032 at 0.052; one run: no fit
add_test(NAME dem_vdepth_resistance COMMAND ${_dv} --resistance --mass 1 --caliber 1.1283791670955126 --density 2
  --depths 0,0.1,0.3 --name row ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt)
set_tests_properties(dem_vdepth_resistance PROPERTIES PASS_REGULAR_EXPRESSION
  "^from_m,to_m,run,v_from_m_s,v_to_m_s,rho_v2_MPa,sigma_MPa,sigma_over_rho_v2,fit_runs,fit_R_MPa,fit_N,fit_rms_MPa\n0,0.1,row,200.00,180.00,0.0724,0.038,0.5249,1,,,\n0.1,0.3,row,180.00,140.00,0.052,0.032,0.6154,1,,,\n$")
add_test(NAME dem_vdepth_resistance_needs COMMAND sh -c "\"$0\" --resistance --caliber 0.1 --density 1 --depths 0,0.1 \"$1\" 2>&1; echo rc=$?"
  ${_dv} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt)
set_tests_properties(dem_vdepth_resistance_needs PROPERTIES PASS_REGULAR_EXPRESSION
  "dem-vdepth: error: --resistance needs --mass\nrc=2\n$")
add_test(NAME dem_surrogate_analytic COMMAND ${_ds} analytic --mass 13 --velocity 250 --slab 0.3)
set_tests_properties(dem_surrogate_analytic PROPERTIES PASS_REGULAR_EXPRESSION "Forrestal et al. \\(1994\\) DOP, semi-infinite concrete: 0.329[0-9] m(.|\n)*modified NDRC DOP: +0.326[0-9] m")
add_test(NAME dem_surrogate_cv_dimensionless
  COMMAND ${_ds} cv --data ${_data} --features dimensionless --folds 3 --repeats 1 --generations 20 --quiet)
set_tests_properties(dem_surrogate_cv_dimensionless PROPERTIES PASS_REGULAR_EXPRESSION "all +n=42 ")

# packing generator: Fuller sampler and a compacted cube on 1 and 2 ranks
add_test(NAME packing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_packing.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks/prep/pack.in)
set_tests_properties(packing PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# uniaxial compression of a small specimen against the deck's stored reference
add_test(NAME deck_uniaxial COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_uniaxial.sh ${CMAKE_BINARY_DIR}/lmp
         ${CMAKE_SOURCE_DIR}/decks ${CMAKE_CURRENT_SOURCE_DIR}/reference/uniaxial.txt)
set_tests_properties(deck_uniaxial PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# fix wall/servo holds the target pressure
add_test(NAME servo_wall COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_servo.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(servo_wall PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# the calibrated sand's rolling friction raises its triaxial friction angle as calibrated
add_test(NAME sand_friction COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sand_friction.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(sand_friction PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# fuzzing of the readers (libFuzzer + ASan/UBSan, 20 s; skipped without clang)
add_test(NAME fuzz_readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run.sh 20)
set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 2
  FAIL_REGULAR_EXPRESSION "ERROR: (AddressSanitizer|libFuzzer)|runtime error:|SUMMARY:")

# the tiny runway on 1 and 2 ranks against its stored reference, and the deck's refusals
add_test(NAME deck_runway COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_runway.sh ${CMAKE_BINARY_DIR}/lmp
         ${CMAKE_SOURCE_DIR}/decks ${CMAKE_CURRENT_SOURCE_DIR}/reference/runway.txt)
set_tests_properties(deck_runway PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# the penetration-resistance test's driver on a tiny concrete target: driven runs, the fit, resumption, refusals
add_test(NAME deck_resistance COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_resistance_deck.sh ${CMAKE_BINARY_DIR}
         ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_resistance PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# cmake --install into a temporary prefix; the installed runway deck run from a copy with lmp on the PATH
add_test(NAME install_prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_prefix PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# the docs: no development history, generated tables current, cited files present, shown commands run
add_test(NAME docs_reference COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_docs.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(docs_reference PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# the sweep driver: kill and resume, the partition path, refusals
add_test(NAME deck_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh ${CMAKE_SOURCE_DIR}/decks ${CMAKE_BINARY_DIR}/lmp)
set_tests_properties(deck_sweep PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 900)
# the validation decks: a tiny shot of each, and their refusals
add_test(NAME deck_validation COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validation.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_validation PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)
# checkpoints of the shot decks: with and without, resumed on 1 and 2 ranks, refusals
add_test(NAME deck_checkpoint COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_checkpoint.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_checkpoint PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# dem-stress-strain and dem-calibrate CLIs: --help, missing file, bad column, bad options, empty data
set(_dss ${CMAKE_BINARY_DIR}/dem-stress-strain)
set(_dcal ${CMAKE_BINARY_DIR}/dem-calibrate)
add_test(NAME dem_stress_strain_help COMMAND ${_dss} --help)
set_tests_properties(dem_stress_strain_help PROPERTIES PASS_REGULAR_EXPRESSION "peak, strain at peak and modulus")
add_test(NAME dem_calibrate_help COMMAND ${_dcal} --help)
set_tests_properties(dem_calibrate_help PROPERTIES PASS_REGULAR_EXPRESSION "until the simulated E and fc are within --tol")
foreach(case
    "ss_missing|${_dss} /nonexistent.csv|/nonexistent.csv"
    "ss_bad_column|${_dss} --y q_Pa ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/decel.txt|no column 'q_Pa'"
    "ss_fit|${_dss} --fit-lo 0.5 --fit-hi 0.2 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/decel.txt|--fit-hi must exceed --fit-lo"
    "ss_empty|${_dss} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty_curve.txt|empty_curve.txt: no data lines"
    "ss_scale|${_dss} --yscale 0 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/decel.txt|--xscale 1.000000 and --yscale 0.000000 must be > 0"
    "cal_missing|${_dcal} --data /nonexistent.data|--data: File does not exist: /nonexistent.data"
    "cal_params|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --params ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --work ${CMAKE_BINARY_DIR}/cal_test_work|empty.csv: no 'variable NAME index VALUE' line"
    "cal_decks|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --decks /nonexistent --work ${CMAKE_BINARY_DIR}/cal_test_work3 -o ${CMAKE_BINARY_DIR}/cal_never.params|--decks /nonexistent: no common/keywords.in there"
    "cal_tol|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --tol 2|--tol: Value 2 not in range"
    "cal_out|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv -o ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv|--out [^ ]*empty.csv exists \\(use --force to replace it\\)"
    "cal_work|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --work ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/calibration_work -o ${CMAKE_BINARY_DIR}/cal_never.params|holds earlier tests \\(use --force or another folder\\)"
    "sur_notjson|${CMAKE_BINARY_DIR}/dem-surrogate predict --model ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --x 1 2 3|empty.csv: not JSON"
    "cal_work_create|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --work /dev/null/sub -o ${CMAKE_BINARY_DIR}/cal_never.params|--work /dev/null/sub: cannot create the folder"
    "vdepth_resistance_mass|${CMAKE_BINARY_DIR}/dem-vdepth --depths 0.1 --resistance ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt|--resistance needs --mass"
    "vdepth_resistance_density|${CMAKE_BINARY_DIR}/dem-vdepth --depths 0.1 --resistance --mass 13 --caliber 0.0762 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/vdepth_decel.txt|--resistance needs --density"
    "cal_lmp|${_dcal} --data ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/empty.csv --lmp /nonexistent/lmp --work ${CMAKE_BINARY_DIR}/cal_test_work2 -o ${CMAKE_BINARY_DIR}/cal_test.params --force|iteration 0: /nonexistent/lmp exited with status")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 args)
  list(GET parts 2 regex)
  separate_arguments(args)
  add_test(NAME cli_${name} COMMAND sh -c "\"$@\" 2>&1; echo exit=$?" sh ${args})
  set_tests_properties(cli_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}(.|\n)*exit=[1-9]")
endforeach()

# decks that once crashed (found by tests/mutate/mutate_decks.py): each must end in a clean ERROR,
# also when the driver deletes the LAMMPS instance after it (RUNWAYDEM_DELETE_ON_ERROR=1)
file(GLOB _crashers ${CMAKE_CURRENT_SOURCE_DIR}/mutate/crashers/*.in)
foreach(deck ${_crashers})
  get_filename_component(name ${deck} NAME_WE)
  # with the 1e308 ghost cutoff, stock LAMMPS's reset_atoms (comm borders) runs
  # into undefined behaviour (the swap count overflows) before create_bonds/gap
  # is reached; under the sanitizer build it then aborts in MPI_Sendrecv, in
  # LAMMPS's own code (doc/hardening.md)
  if(RUNWAYDEM_SANITIZE AND name STREQUAL "beam_comm_cutoff_1e308")
    continue()
  endif()
  add_test(NAME crasher_${name} COMMAND sh -c "cd \"$1\" && \"$0\" -in \"$2\" -var nsteps 300 -log none 2>&1; echo exit=$?"
           ${CMAKE_BINARY_DIR}/lmp ${CMAKE_CURRENT_BINARY_DIR} ${deck})
  set_tests_properties(crasher_${name} PROPERTIES ENVIRONMENT "${_deck_env};RUNWAYDEM_DELETE_ON_ERROR=1"
                       PASS_REGULAR_EXPRESSION "ERROR: (.|\n)*exit=1\n")
endforeach()

# LAMMPS's own force-style testers on YAML references of the project's styles
add_subdirectory(force-styles)

# the isotropic compaction deck on a tiny cube: the curve, its monotonic rise, the elastic bulk modulus, refusals
# decks/calibration/dif.sh: the dynamic increase factors at 100 /s with and without the shear cap
add_test(NAME deck_dif COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_dif.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_dif PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600 PASS_REGULAR_EXPRESSION "PASS")
# the loose sand packing (friction, porosity 0.45) and the oedometer deck: jammed, the compression curve with and without crushing, 2 ranks, refusals
add_test(NAME deck_oedometer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_oedometer.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_oedometer PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600 PASS_REGULAR_EXPRESSION "PASS")
# the periodic drained triaxial deck on the loose sand: consolidation, the curve to 1%, the lateral servo, contraction, refusals
add_test(NAME deck_triaxial_periodic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_triaxial_periodic.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_triaxial_periodic PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600 PASS_REGULAR_EXPRESSION "PASS")
add_test(NAME deck_compaction COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_compaction.sh ${CMAKE_BINARY_DIR}/lmp ${CMAKE_SOURCE_DIR}/decks)
set_tests_properties(deck_compaction PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 600)

# doc/results' gather scripts (resistance fits, quasi-static screens) on hand-made folders
add_test(NAME gather_scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_gather.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(gather_scripts PROPERTIES PASS_REGULAR_EXPRESSION "PASS: gather scripts" TIMEOUT 60)

# bench/run.sh's MPI x OpenMP section end to end on a tiny packing (the
# timings themselves are the benchmark's, doc/performance.md)
add_test(NAME bench_hybrid_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bench.sh ${CMAKE_SOURCE_DIR}/bench/run.sh)
set_tests_properties(bench_hybrid_smoke PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 300 PASS_REGULAR_EXPRESSION "PASS: bench")

# decks/runway/critical.sh's bracketing, bisection, resume and refusals on a stand-in lmp
add_test(NAME critical_driver
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_critical.sh ${CMAKE_SOURCE_DIR}/decks/runway/critical.sh
          ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/mock_runway_lmp.sh ${CMAKE_BINARY_DIR})
set_tests_properties(critical_driver PROPERTIES ENVIRONMENT "${_deck_env}" TIMEOUT 300 PASS_REGULAR_EXPRESSION "PASS: critical-velocity driver")
