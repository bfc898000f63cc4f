find_package(GTest REQUIRED)

add_library(test_support STATIC lammps_session.cpp test_main.cpp)
target_link_libraries(test_support PUBLIC brittledem GTest::gtest)

function(brittle_gtest name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE test_support)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()

# pure functions
add_executable(test_contact_law test_contact_law.cpp)
target_link_libraries(test_contact_law PRIVATE brittledem GTest::gtest GTest::gtest_main)
add_test(NAME contact_law COMMAND test_contact_law)
add_executable(test_face_contact test_face_contact.cpp)
target_link_libraries(test_face_contact PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_face_contact PRIVATE -Wall -Wextra)
add_test(NAME face_contact COMMAND test_face_contact)

find_package(Eigen3 REQUIRED NO_MODULE)
add_executable(test_timestep test_timestep.cpp)
target_link_libraries(test_timestep PRIVATE brittledem Eigen3::Eigen GTest::gtest GTest::gtest_main)
target_compile_options(test_timestep PRIVATE -Wall -Wextra)
add_test(NAME timestep COMMAND test_timestep)
set_tests_properties(timestep PROPERTIES LABELS stability)

brittle_gtest(test_bond_brittle)
add_test(NAME bond_brittle COMMAND test_bond_brittle)

brittle_gtest(test_persistence)
add_test(NAME persistence COMMAND test_persistence)

brittle_gtest(test_parallel)
target_compile_definitions(test_parallel PRIVATE BRITTLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME parallel_np2
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --allow-run-as-root --oversubscribe
          ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_parallel> ${MPIEXEC_POSTFLAGS}
          --gtest_filter=-Parallel.CrackAlongTheSubdomainBoundary*)
add_test(NAME stability_mpi_boundary
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --allow-run-as-root --oversubscribe
          ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_parallel> ${MPIEXEC_POSTFLAGS}
          --gtest_filter=Parallel.CrackAlongTheSubdomainBoundary*)
set_tests_properties(stability_mpi_boundary PROPERTIES LABELS stability)

# --- the launcher and bad input: each fault must stop with its own message
set(LMP $<TARGET_FILE:lmp_brittle>)
set(DECKS ${CMAKE_CURRENT_SOURCE_DIR}/decks)
function(bad_input name vars regex)
  add_test(NAME bad_input_${name}
    COMMAND ${LMP} -log none -in ${DECKS}/in.bad_input ${vars})
  set_tests_properties(bad_input_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
bad_input(valid_deck_runs "" "bad_input: no error")
# silent mistakes warned about at setup (issue 19), each naming the fix to use
bad_input(warn_sphere_inertia "-var;integrator;nve/sphere;-var;steps;5"
  "WARNING: Bond brittle: fix nve nve/sphere turns the disks as spheres \\(inertia 2/5 m r\\^2\\); bond brittle's disks are discs: use 'fix nve all nve/sphere disc'.*bad_input: no error")
bad_input(warn_no_rotation "-var;integrator;nve;-var;steps;5"
  "WARNING: Bond brittle: fix nve nve moves the disks but does not turn them \\(omega stays fixed while the bonds apply torques\\): use 'fix nve all nve/sphere disc'")
bad_input(warn_no_enforce2d "-var;plane;print no-plane;-var;steps;5"
  "WARNING: Bond brittle: no fix enforce2d in this 2D run: out-of-plane forces and velocities that other commands introduce would grow; use 'fix ID all enforce2d'")
bad_input(no_warning_when_right "-var;steps;5" "bad_input: no error")
set_tests_properties(bad_input_no_warning_when_right PROPERTIES FAIL_REGULAR_EXPRESSION "WARNING: Bond brittle")
bad_input(nu_above_third "-var;nu;0.35" "ERROR: Bond coeff brittle: nu = 0.35 is outside \\(-1, 1/3\\]")
bad_input(nu_0.34_refused "-var;nu;0.34" "ERROR: Bond coeff brittle: nu = 0.34 is outside \\(-1, 1/3\\]")
set_tests_properties(bad_input_nu_0.34_refused PROPERTIES LABELS stability)
bad_input(nu_minus_one "-var;nu;-1" "ERROR: Bond coeff brittle: nu = -1 is outside \\(-1, 1/3\\]")
bad_input(negative_E "-var;E;-5" "ERROR: Bond coeff brittle: E = -5 must be finite and > 0")
bad_input(negative_damp "-var;damp;-0.1" "ERROR: Bond coeff brittle: damp = -0.1 must be finite and >= 0")
# infinite and overflowing values are refused, naming the value (issue 13, item 8)
bad_input(infinite_E "-var;E;1e400" "ERROR: Bond coeff brittle: E = 1e400 must be finite and > 0")
bad_input(huge_E_overflows_kn "-var;E;1e308;-var;extra;h 1e10"
  "ERROR: Bond coeff brittle: E = 1e308 and nu = 0.142857142857 give a contact stiffness kn = inf that is not finite")
bad_input(infinite_h "-var;extra;h 1e400" "ERROR: Bond coeff brittle: thickness h = 1e400 must be finite and > 0")
bad_input(infinite_damp "-var;damp;1e400" "ERROR: Bond coeff brittle: damp = 1e400 must be finite and >= 0")
bad_input(huge_slots "-var;bondargs;slots 100000000000000000000"
  "ERROR: Bond style brittle: slots = 100000000000000000000 must be in \\[1, 64\\]")
bad_input(infinite_guard "-var;bondargs;guard 1e400" "ERROR: Bond style brittle: guard = 1e400 must be in \\[0, 1\\]")
bad_input(critical_keyword "-var;bondargs;critical maybe" "ERROR: Bond style brittle: critical must be error or warn, got maybe")
bad_input(infinite_kic "-var;fixbreak;fix b all brittle/break 1 kic 1e400"
  "ERROR: Fix brittle/break: kic = 1e400 must be finite and > 0")
bad_input(infinite_boundary_velocity "-var;cmd;fix w all brittle/boundary 1e400 NULL"
  "ERROR: Fix brittle/boundary: vx = 1e400 is not finite")
bad_input(negative_infinite_boundary_velocity "-var;cmd;fix w all brittle/boundary NULL -1e400"
  "ERROR: Fix brittle/boundary: vy = -1e400 is not finite")
bad_input(boundary_velocity_modify_frees_held "-var;cmd;if 1 then 'fix w all brittle/boundary 0.0 NULL' 'fix_modify w velocity NULL 0.0'"
  "ERROR: Fix_modify w velocity: vx = NULL, but fix w holds vx \\(a held component stays held, a free one free\\)")
bad_input(boundary_velocity_modify_not_finite "-var;cmd;if 1 then 'fix w all brittle/boundary 0.0 NULL' 'fix_modify w velocity 1e400 NULL'"
  "ERROR: Fix brittle/boundary fix_modify velocity: vx = 1e400 is not finite")
bad_input(boundary_velocity_modify_too_few "-var;cmd;if 1 then 'fix w all brittle/boundary 0.0 NULL' 'fix_modify w velocity 0.0'"
  "ERROR: Fix_modify w velocity: expected 'velocity vx vy' \\(a velocity or NULL each\\)")
bad_input(boundary_velocity_beyond_a_radius_per_step "-var;cmd;fix w all brittle/boundary 1e10 NULL"
  "ERROR: Fix w brittle/boundary: vx = 1e\\+10 moves the group 2e\\+07 disk radii per time step \\(0.001\\); at most 1 is possible")
bad_input(infinite_timestep_fraction "-var;cmd;brittle/timestep 1e400"
  "ERROR: Brittle/timestep: F = 1e400 must be finite and > 0")
bad_input(infinite_crack_coordinate "-var;cmd;brittle/crack 0 -1e400 1 1"
  "ERROR: Brittle/crack: segment coordinate -inf is not finite")
bad_input(unknown_keyword "-var;extra;stiff 3" "ERROR: Bond coeff brittle: unknown keyword stiff")
bad_input(dimension_3 "-var;dim;3" "ERROR: Bond style brittle is a 2D model: it requires 'dimension 2'")
bad_input(no_sphere_attributes "-var;style;bond;-var;sphere;0"
  "ERROR: Bond style brittle requires atom attributes radius, rmass, omega and torque")
bad_input(newton_bond_on "-var;newton;on" "ERROR: Bond style brittle requires newton_bond off")
bad_input(no_ghost_velocities "-var;vel;no" "ERROR: Bond style brittle with damp > 0 requires ghost velocities: use 'comm_modify vel yes'")

add_test(NAME launcher_clear COMMAND ${LMP} -log none -in ${DECKS}/in.clear)
# restart files written before the settings had a format number still read
add_test(NAME restart_first_format COMMAND ${LMP} -log none -in ${DECKS}/in.restart_format1
  -var data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(restart_first_format PROPERTIES
  PASS_REGULAR_EXPRESSION "format 1 restart: broken 38 ebond 0.002793216683352")
# restart files of fix brittle/continue's first format (no digest) still continue the run
add_test(NAME restart_continue_first_format COMMAND ${LMP} -log none -in ${DECKS}/in.continue_format1
  -var decks ${DECKS} -var data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(restart_continue_first_format PROPERTIES
  PASS_REGULAR_EXPRESSION "continue format 1: the same" FAIL_REGULAR_EXPRESSION "ERROR")
set_tests_properties(launcher_clear PROPERTIES
  PASS_REGULAR_EXPRESSION "pass 2: bond style brittle ok" FAIL_REGULAR_EXPRESSION "ERROR")
add_test(NAME launcher_restart2data
  COMMAND bash -c "'${LMP}' -log none -r2data clear_test.restart r2d_test.data && grep -q '^BRITTLE_BONDS' r2d_test.data && grep -q '^forces yes' r2d_test.data && echo state-written")
set_tests_properties(launcher_restart2data PROPERTIES DEPENDS launcher_clear
  PASS_REGULAR_EXPRESSION "state-written")

brittle_gtest(test_example_elastic)
target_compile_definitions(test_example_elastic PRIVATE BRITTLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME example_elastic COMMAND test_example_elastic)

# a material the hexagonal lattice cannot represent is refused, naming the limit
add_test(NAME bad_input_material_pmma
  COMMAND ${LMP} -log none -in ${CMAKE_SOURCE_DIR}/examples/elastic/in.elastic
          -var units si -var material pmma -var potdir ${CMAKE_SOURCE_DIR}/potentials)
set_tests_properties(bad_input_material_pmma PROPERTIES
  PASS_REGULAR_EXPRESSION "ERROR: Bond coeff brittle: nu = 0.374 is outside \\(-1, 1/3\\]")

# python3-lammps: Debian's interpreter, not whichever python3 is first on PATH
set(python_found "")
foreach(candidate /usr/bin/python3 python3)
  execute_process(COMMAND ${candidate} -c "import lammps, numpy" RESULT_VARIABLE rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(python_found ${candidate})
    break()
  endif()
endforeach()
if(python_found)
  add_test(NAME python_register COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_register.py)
  set_tests_properties(python_register PROPERTIES
    ENVIRONMENT "BRITTLE_DEM_LIB=$<TARGET_FILE:brittledem>")
else()
  message(WARNING "No python3 with the lammps and numpy modules: python_register test skipped")
endif()

# the quasi-static solver's linear statics (pure: no LAMMPS instance)
add_executable(test_static_system test_static_system.cpp)
target_link_libraries(test_static_system PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_static_system PRIVATE -Wall -Wextra)
add_test(NAME static_system COMMAND test_static_system)
# the same tests with Eigen's SimplicialLDLT, the factorisation used where
# CHOLMOD is not found (pure C++ and Eigen: no LAMMPS needed)
add_executable(test_static_system_eigen test_static_system.cpp
  ${PKG_DIR}/brittle_static_system.cpp ${PKG_DIR}/brittle_static_factor.cpp)
target_include_directories(test_static_system_eigen PRIVATE ${PKG_DIR})
target_link_libraries(test_static_system_eigen PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main)
target_compile_options(test_static_system_eigen PRIVATE -Wall -Wextra)
add_test(NAME static_system_eigen COMMAND test_static_system_eigen)

add_executable(test_pair_criterion test_pair_criterion.cpp)
target_link_libraries(test_pair_criterion PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_pair_criterion PRIVATE -Wall -Wextra)
add_test(NAME pair_criterion COMMAND test_pair_criterion)

add_executable(test_check_skip test_check_skip.cpp)
target_link_libraries(test_check_skip PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_check_skip PRIVATE -Wall -Wextra)
add_test(NAME check_skip_bound COMMAND test_check_skip)

add_executable(test_disk_pairs test_disk_pairs.cpp)
target_link_libraries(test_disk_pairs PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_disk_pairs PRIVATE -Wall -Wextra)
add_test(NAME disk_pairs COMMAND test_disk_pairs)

brittle_gtest(test_fix_brittle_break)
add_test(NAME fix_brittle_break COMMAND test_fix_brittle_break)
bad_input(break_needs_kic "-var;fixbreak;fix b all brittle/break 1" "ERROR: Illegal fix brittle/break command")
bad_input(break_kic_negative "-var;fixbreak;fix b all brittle/break 1 kic -1" "ERROR: Fix brittle/break: kic = -1 must be finite and > 0")
bad_input(break_rule "-var;fixbreak;fix b all brittle/break 1 kic 1 rule some" "ERROR: Fix brittle/break: rule must be all or worst, got some")
bad_input(break_pairs "-var;fixbreak;fix b all brittle/break 1 kic 1 pairs both" "ERROR: Fix brittle/break: pairs must be intact, any, tip or track, got both")
bad_input(break_tip_domain "-var;fixbreak;fix b all brittle/break 1 kic 1 pairs track tip_domain 3 2"
  "ERROR: Fix brittle/break: tip_domain needs 0 < r_in < r_out \\(in disk diameters\\), got 3 2")
bad_input(break_tip_integral "-var;fixbreak;fix b all brittle/break 1 kic 1 pairs track tip_integral bent"
  "ERROR: Fix brittle/break: tip_integral must be straight, kinked or kinked/t, got bent")
bad_input(break_keyword "-var;fixbreak;fix b all brittle/break 1 kic 1 speed 2" "ERROR: Fix brittle/break: unknown keyword speed")
bad_input(break_timing "-var;fixbreak;fix b all brittle/break 1 kic 1 timing soon" "ERROR: Fix brittle/break: timing must be auto, crossing or check, got soon")
bad_input(break_timing_worst "-var;fixbreak;fix b all brittle/break 1 kic 1 rule worst timing crossing"
  "ERROR: Fix brittle/break: timing crossing needs rule all \\(rule worst breaks one bond per check, however long ago the others crossed K_IC\\): use timing check")
# skip auto, the default: skips where the bound applies (pairs intact or tip,
# the only fix brittle/break), and runs every check elsewhere, without error
bad_input(break_skip_auto_skips "-var;fixbreak;fix b all brittle/break 1 kic 1;-var;steps;20"
  "skip left out 19 checks so far.*bad_input: no error")
bad_input(break_skip_auto_track "-var;fixbreak;fix b all brittle/break 1 kic 1 pairs track;-var;steps;20" "bad_input: no error")
bad_input(break_skip_auto_two_fixes "-var;fixbreak;fix b all brittle/break 1 kic 1;-var;cmd;fix c all brittle/break 2 kic 1;-var;steps;20"
  "bad_input: no error")
set_tests_properties(bad_input_break_skip_auto_track bad_input_break_skip_auto_two_fixes PROPERTIES FAIL_REGULAR_EXPRESSION "skip left out")
bad_input(break_lattice_factor "-var;fixbreak;fix b all brittle/break 1 kic 1 lattice_factor 3" "ERROR: Fix brittle/break: lattice_factor 3 must be none, auto or a value in \\(0, 2\\]")

# lattices the criterion cannot serve are named at setup (issue 13, item 11)
function(degenerate_case scene regex)
  add_test(NAME degenerate_lattice_${scene}
    COMMAND ${LMP} -log none -in ${DECKS}/in.degenerate -var scene ${scene})
  set_tests_properties(degenerate_lattice_${scene} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
degenerate_case(chain "WARNING: Fix brittle/break: 20 bonds \\(e.g. 1-2\\) are in no pair of adjacent bonds \\(60 degrees apart\\) at either end, so the criterion never breaks them")
degenerate_case(duplicates "WARNING: Fix brittle/break: 96 disks \\(e.g. [0-9]+\\) have more than 6 bonds \\(up to 12\\).*WARNING: Fix brittle/break: [0-9]+ pairs of bonds of a disk \\(e.g. disk [0-9]+\\) point the same way")
degenerate_case(hex "degenerate: run completed")
set_tests_properties(degenerate_lattice_hex PROPERTIES FAIL_REGULAR_EXPRESSION "WARNING: Fix brittle/break")
# bond_style hybrid: the brittle bonds keep their time-step policy (issue 13, item 9)
add_test(NAME hybrid_bonds_keep_the_guard COMMAND ${LMP} -log none -in ${DECKS}/in.hybrid -var dt 0.05)
set_tests_properties(hybrid_bonds_keep_the_guard PROPERTIES PASS_REGULAR_EXPRESSION
  "WARNING: Bond brittle: the critical time step covers bond style brittle only; 168 bonds of other styles.*ERROR: Bond brittle: timestep 0.05 is 8.4[0-9]* times the critical time step")
add_test(NAME hybrid_runs_with_the_fracture_fix COMMAND ${LMP} -log none -in ${DECKS}/in.hybrid)
set_tests_properties(hybrid_runs_with_the_fracture_fix PROPERTIES PASS_REGULAR_EXPRESSION "hybrid: run completed"
  FAIL_REGULAR_EXPRESSION "ERROR")
# checkpoints on 2 ranks continue on 1 and 2, and the rupture file joins (issue 13, items 1-2)
if(python_found)
  add_test(NAME checkpoint_np2
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_checkpoint.py ${LMP} ${MPIEXEC_EXECUTABLE})
endif()
# a fracture run above the critical step stops at setup (issue 13, item 5)
add_test(NAME panel_above_critical_step_refused
  COMMAND ${LMP} -log none -in ${CMAKE_SOURCE_DIR}/examples/tension-panel/in.panel -var Ld 11 -var dtfactor 1.02)
set_tests_properties(panel_above_critical_step_refused PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: Bond brittle: timestep [0-9.e-]+ is 1.02 times the critical time step [0-9.e-]+ \\(rotation mode of disk [0-9]+\\)")
# fix brittle/peak: bad input (its behaviour is in test_bookkeeping)
bad_input(peak_needs_variable "-var;cmd;fix p all brittle/peak 10 c_E" "ERROR: Fix brittle/peak: the value must be an equal-style variable v_name, got c_E")
bad_input(peak_unknown_variable "-var;cmd;fix p all brittle/peak 10 v_nothing" "ERROR: Fix brittle/peak: variable nothing does not exist")
# the example decks keep out max() of a fix vector inside fix halt, which
# LAMMPS 29Sep2021 evaluates badly on several ranks (issue 13, item 14)
add_test(NAME examples_avoid_max_of_fix_vector
  COMMAND bash -c "! grep -n 'max(f_' '${CMAKE_SOURCE_DIR}'/examples/*/in.* && echo clean")
set_tests_properties(examples_avoid_max_of_fix_vector PROPERTIES PASS_REGULAR_EXPRESSION "clean")
# brittle/quasistatic: the independent Python solver, MODEL.md 6, two ranks (issue 15)
if(python_found)
  add_test(NAME quasistatic_matches_python_solver
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_quasistatic.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(quasistatic_matches_python_solver PROPERTIES LABELS static
    ENVIRONMENT "BRITTLE_DEM_LIB=$<TARGET_FILE:brittledem>" FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# a restart is a continuation (issue 18): split at steps with and without a
# rupture, damped and undamped, 1 and 2 ranks, written on 2 read on 1
if(python_found AND MPIEXEC_EXECUTABLE)
  # test_continuation.py MODE (its docstring): the deck split, the split run against the unsplit
  function(continuation_test name)
    add_test(NAME ${name}
      COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_continuation.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR} ${ARGN})
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
  endfunction()
  continuation_test(restart_continues_the_run)
  # the same split by write_data / read_data (the data file carries the forces too)
  continuation_test(data_file_continues_the_run data)
  # pairs track: the reference positions and tip lines come back too
  continuation_test(restart_continues_the_run_track track)
  # a second run command continues the run (pairs track's tracker built anew at its setup)
  continuation_test(second_run_continues_the_run second_run)
  # pairs track, timing crossing split by a data file: its section carries their state as well
  continuation_test(data_file_continues_the_run_track data_track)
  continuation_test(data_file_continues_the_run_crossing data_crossing)
  continuation_test(restart_continues_the_run_crossing crossing)
  # fix brittle/break skip yes: the checks it leaves out change no continuation
  continuation_test(restart_continues_the_run_crossing_skip crossing_skip)
  continuation_test(data_file_continues_the_run_crossing_skip data_crossing_skip)
  # pairs track in a run against the exact solver, and on 2 ranks
  add_test(NAME tip_track_in_a_run
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_tip_track_dynamic.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(tip_track_in_a_run PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# LAMMPS built from source with the package in-tree and as a plugin
# (issue 20): configure with -D BRITTLE_DEM_SOURCE_LAMMPS=DIR after
# scripts/build-lammps-from-source.sh DIR
set(BRITTLE_DEM_SOURCE_LAMMPS "" CACHE PATH "builds of scripts/build-lammps-from-source.sh, to test")
if(python_found AND BRITTLE_DEM_SOURCE_LAMMPS)
  add_test(NAME lammps_built_from_source
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_lammps_builds.py ${LMP}
      $<TARGET_FILE:brittledem_plugin> ${BRITTLE_DEM_SOURCE_LAMMPS} ${CMAKE_SOURCE_DIR})
  set_tests_properties(lammps_built_from_source PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# LIGGGHTS-PUBLIC 3.8 built from Debian's source with the package (issue
# 21): configure with -D BRITTLE_DEM_SOURCE_LIGGGHTS=DIR after
# scripts/build-liggghts-from-source.sh DIR
set(BRITTLE_DEM_SOURCE_LIGGGHTS "" CACHE PATH "build of scripts/build-liggghts-from-source.sh, to test")
if(python_found AND BRITTLE_DEM_SOURCE_LIGGGHTS)
  add_test(NAME liggghts_built_from_source
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_liggghts.py ${LMP}
      ${BRITTLE_DEM_SOURCE_LIGGGHTS} ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(liggghts_built_from_source PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# pairs tip against the paper's pairs intact at lattice angles (issue 14)
if(python_found)
  add_test(NAME orientation_pairs_tip
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_orientation.py ${LMP} ${CMAKE_SOURCE_DIR})
  set_tests_properties(orientation_pairs_tip PROPERTIES LABELS static FAIL_REGULAR_EXPRESSION "FAIL")
  add_test(NAME orientation_pairs_track
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_tip_track.py ${LMP} ${CMAKE_SOURCE_DIR})
  set_tests_properties(orientation_pairs_track PROPERTIES LABELS static FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# examples/hole's study deck (benchmarks/orientation.py) at a general angle:
# builds, grows, and its path tool reports
add_test(NAME example_hole_study
  COMMAND ${LMP} -log none -in in.hole_study -var R 6 -var phi PI/12 -var nmax 10
    -var ruptures ${CMAKE_CURRENT_BINARY_DIR}/hole.ruptures -var pathinc ${CMAKE_CURRENT_BINARY_DIR}/hole_path.inc
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/hole)
set_tests_properties(example_hole_study PROPERTIES
  PASS_REGULAR_EXPRESSION "hole: first rupture at \\([-0-9.]+, [-0-9.]+\\): [0-9.]+ d from the equator")
# examples/hole, the 30-line SI deck, with 2 mm disks: builds with
# brittle/lattice, breaks, and stops through its fix halt; it runs in a
# scratch folder whose ../../potentials is the repository's
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hole_example/run)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/potentials ${CMAKE_CURRENT_BINARY_DIR}/potentials SYMBOLIC)
add_test(NAME example_hole
  COMMAND ${LMP} -log none -in ${CMAKE_SOURCE_DIR}/examples/hole/in.hole -var d 2e-3
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hole_example/run)
set_tests_properties(example_hole PROPERTIES
  PASS_REGULAR_EXPRESSION "Brittle/lattice: [0-9]+ disks.*Fix halt condition for fix-id stop met on step"
  FAIL_REGULAR_EXPRESSION "ERROR|WARNING: Bond brittle")
# ... and at most 30 lines that are not comments
add_test(NAME example_hole_is_short
  COMMAND bash -c "n=$(grep -v '^[[:space:]]*#' '${CMAKE_SOURCE_DIR}/examples/hole/in.hole' | grep -c -v '^[[:space:]]*$'); echo \"$n lines\"; [ $n -le 30 ] && echo short")
set_tests_properties(example_hole_is_short PROPERTIES PASS_REGULAR_EXPRESSION "short")
function(quasistatic_case name regex)
  add_test(NAME quasistatic_${name} COMMAND ${LMP} -log none -in ${DECKS}/in.quasistatic -var case ${name})
  set_tests_properties(quasistatic_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
quasistatic_case(restart "quasistatic restart: broken before 11, after restart 11.*quasistatic data file: broken before 11, after read_data 11")
quasistatic_case(deleted_partner "quasistatic after delete_atoms: broken [0-9]+")
quasistatic_case(empty_group "ERROR: Brittle/quasistatic: group none of displace has no atoms")
quasistatic_case(conflict "ERROR.*Brittle/quasistatic: conflicting constraints: atom [0-9]+ is held at dy = 1 and 0 \\(group all\\)")
quasistatic_case(no_displace "ERROR: Brittle/quasistatic: no displace keyword: nothing loads the lattice")
quasistatic_case(not_a_break_fix "ERROR: Brittle/quasistatic: fix other is not a fix brittle/break")
quasistatic_case(loaded "ERROR.*Brittle/quasistatic starts from an unloaded lattice, but bond [0-9]+-[0-9]+ has dn = ")
quasistatic_case(unheld_measure "ERROR: Brittle/quasistatic: measure top x: 8 disks of the group do not have that component displaced")
# the hinged triangle is disks 3, 4, 5 turning about 3: the pivot that
# CHOLMOD finds zero (or round-off) is at 4 or 5, x or y, depending on the
# machine's BLAS; each names the mechanism
quasistatic_case(hinge "ERROR.*Brittle/quasistatic: the stiffness is singular( to round-off,)? at the [xy] displacement of a disk near atom [45]: a part of the lattice can move without deforming it")
# brittle/result writes valid JSON (issue 13, item 6)
if(python_found)
  add_test(NAME result_json COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_result_json.py ${LMP})
endif()

brittle_gtest(test_example_panels)
target_compile_definitions(test_example_panels PRIVATE BRITTLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME example_tension_panels COMMAND test_example_panels)

brittle_gtest(test_example_kfield)
target_compile_definitions(test_example_kfield PRIVATE BRITTLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME example_boundary_layer COMMAND test_example_kfield)

brittle_gtest(test_bookkeeping)
add_test(NAME bookkeeping COMMAND test_bookkeeping)

brittle_gtest(test_energy_account)
target_compile_definitions(test_energy_account PRIVATE BRITTLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME energy_account COMMAND test_energy_account)

# --- stability suite: ctest -L stability
brittle_gtest(test_stability)
target_compile_definitions(test_stability PRIVATE BRITTLE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME stability COMMAND test_stability)
set_tests_properties(stability PROPERTIES LABELS stability)
# the time-step policy: above guard x the critical step the setup warns; above
# the critical step it stops naming the mode and the limit, unless 'critical
# warn', and then the run diverges and stops naming the atoms; just below it
# the run completes (the bound is sharp on these lattices)
function(guard_case name vars regex)
  add_test(NAME stability_guard_${name}
    COMMAND ${LMP} -log none -in ${DECKS}/in.guard ${vars})
  set_tests_properties(stability_guard_${name} PROPERTIES LABELS stability
    PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
guard_case(1.5x_stops_at_setup "-var;factor;1.5"
  "ERROR: Bond brittle: timestep [0-9.e-]+ is 1.5 times the critical time step [0-9.e-]+ \\(rotation mode of disk [0-9]+\\): the run would be unstable.*critical warn")
guard_case(1.5x_critical_warn_then_stops "-var;factor;1.5;-var;critical;warn"
  "WARNING: Bond brittle: timestep [0-9.e-]+ is 1.5 times the critical time step.*ERROR on proc 0: Bond brittle: unstable run at step [0-9]+: .* on [0-9]+ atom.s., IDs [0-9]")
guard_case(1.02x_diverges "-var;factor;1.02;-var;critical;warn" "ERROR on proc 0: Bond brittle: unstable run at step")
guard_case(0.98x_completes "-var;factor;0.98" "timestep [0-9.e-]+ exceeds 0.5.*guard: run completed")
set_tests_properties(stability_guard_0.98x_completes PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR")
# a chain (nu 0.25, its zone-edge mode limits): the bound holds and is sharp
# there too (the old per-disk estimate was sqrt 2 too long a step)
guard_case(chain_0.98x_completes "-var;scene;chain;-var;factor;0.98" "translation mode.*guard: run completed")
set_tests_properties(stability_guard_chain_0.98x_completes PROPERTIES FAIL_REGULAR_EXPRESSION "ERROR")
guard_case(chain_1.02x_diverges "-var;scene;chain;-var;factor;1.02;-var;critical;warn"
  "ERROR on proc 0: Bond brittle: unstable run at step")
# with bond damping the limit is (sqrt(1 + zeta^2) - zeta) of the undamped one
# (brittle_timestep.h): sharp as well, at a damping fraction of 0.3 and 0.7
foreach(damp 0.3 0.7)
  add_test(NAME stability_guard_damp${damp}_1.02x_diverges
    COMMAND ${LMP} -log none -in ${DECKS}/in.guard -var factor 1.02 -var damp ${damp} -var critical warn)
  add_test(NAME stability_guard_damp${damp}_0.98x_completes
    COMMAND ${LMP} -log none -in ${DECKS}/in.guard -var factor 0.98 -var damp ${damp})
  set_tests_properties(stability_guard_damp${damp}_1.02x_diverges PROPERTIES LABELS stability
    PASS_REGULAR_EXPRESSION "ERROR on proc 0: Bond brittle: unstable run at step")
  set_tests_properties(stability_guard_damp${damp}_0.98x_completes PROPERTIES LABELS stability
    PASS_REGULAR_EXPRESSION "guard: run completed" FAIL_REGULAR_EXPRESSION "ERROR")
endforeach()
add_test(NAME stability_guard_non_finite_names_atom
  COMMAND ${LMP} -log none -in ${DECKS}/in.guard -var factor 0.3 -var inject 1)
set_tests_properties(stability_guard_non_finite_names_atom PROPERTIES LABELS stability
  PASS_REGULAR_EXPRESSION "ERROR on proc 0: Bond brittle: unstable run at step 1: .* on 1 atom.s., IDs 5:")

# issue 4, mixed mode: the crack-path tool, the beam and the biaxial plate (Python drivers)
if(python_found)
  add_test(NAME crack_path_tool
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_mixed_mode.py crack_path)
  add_test(NAME example_beam
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_mixed_mode.py beam ${LMP} ${CMAKE_SOURCE_DIR})
  add_test(NAME example_biaxial_crack_faces
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_mixed_mode.py biaxial_faces ${LMP} ${CMAKE_SOURCE_DIR})
  set_tests_properties(crack_path_tool example_beam example_biaxial_crack_faces PROPERTIES
    FAIL_REGULAR_EXPRESSION "FAIL")
  # the deck's quasi-static growth against the exact static path (needs the solver's library)
  add_test(NAME example_biaxial_quasi_static
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_mixed_mode.py biaxial_quasi_static ${LMP} ${CMAKE_SOURCE_DIR})
  # the deck and the static solver build the same beam tips
  add_test(NAME beam_tips_match_static_solver
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_mixed_mode.py beam_tips ${LMP} ${CMAKE_SOURCE_DIR})
  set_tests_properties(example_biaxial_quasi_static beam_tips_match_static_solver PROPERTIES LABELS static
    ENVIRONMENT "BRITTLE_DEM_LIB=$<TARGET_FILE:brittledem>" FAIL_REGULAR_EXPRESSION "FAIL")
endif()

# dump no leaves out the lattice file, so the deck skips the crack-face check that reads it
# (it stopped with a Python traceback and MPI_ABORT before)
set(bx ${CMAKE_CURRENT_BINARY_DIR}/biaxial_dump_no)
add_test(NAME example_biaxial_dump_no_skips_face_check
  COMMAND ${LMP} -log none -in in.biaxial -var Ld 11 -var solver quasistatic -var dump no
          -var ruptures ${bx}.rup -var series ${bx}.series -var bonds ${bx}.bonds -var lattice ${bx}.lattice
          -var kinkfile ${bx}.kink.inc -var pathfile ${bx}.path.json
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/examples/biaxial)
set_tests_properties(example_biaxial_dump_no_skips_face_check PROPERTIES
  PASS_REGULAR_EXPRESSION "biaxial: crack faces: largest overlap none d .* over none bonds")

# fix brittle/break skip yes: the same ruptures and results as checking every time
if(python_found)
  add_test(NAME check_skip_changes_nothing
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_skip.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(check_skip_changes_nothing PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()

# issue 17: the speed-up changed no physics; the panels at L/d 22 against the
# rupture records and Sigma_max of the code before it (tests/data/panel22)
if(python_found)
  foreach(case mt_intact mt_tip dent_tip mt_intact_skip dent_tip_skip)
    add_test(NAME panel_reference_${case}
      COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_panel_reference.py ${LMP} ${CMAKE_SOURCE_DIR} ${case})
  endforeach()
endif()

# the young branch's kink functions (tip_integral kinked/t) are the finite-element ones
if(python_found)
  add_test(NAME kink_functions_table
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_kink_table.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(kink_functions_table PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()

# the panel's hold protocol follows the exact quasi-static growth where the
# standard run leaves it (issue 14's dynamics bar), on 1 and 2 ranks
if(python_found)
  add_test(NAME panel_hold_follows_exact_growth
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_panel_hold.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(panel_hold_follows_exact_growth PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()

# the continuum crack-growth reference (benchmarks/fe_growth.py): its cut mesh in an exact
# Williams field, the kink measure of a path, the extrapolation to da -> 0
if(python_found)
  add_test(NAME fe_growth_reference
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_fe_growth.py ${CMAKE_SOURCE_DIR})
  set_tests_properties(fe_growth_reference PROPERTIES LABELS static FAIL_REGULAR_EXPRESSION "FAIL")
endif()

# the quasi-static reference solver (python/brittle_static.py, benchmarks/static_reference.py)
if(python_found)
  foreach(part patch panels beam kfield)
    add_test(NAME static_reference_${part}
      COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_static_reference.py ${part})
    set_tests_properties(static_reference_${part} PROPERTIES LABELS static
      ENVIRONMENT "BRITTLE_DEM_LIB=$<TARGET_FILE:brittledem>" FAIL_REGULAR_EXPRESSION "FAIL")
  endforeach()
endif()

# data files at any size (issue 18): 102,000 disks with 6-digit IDs, broken,
# face and dropped bonds round-trip exactly (written on 1 and 2 ranks, read
# on 1 and 2); data files of the first format (BRITTLE_STATE rows) still read
if(python_found AND MPIEXEC_EXECUTABLE)
  add_test(NAME data_file_state_round_trip
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_data_state.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(data_file_state_round_trip PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# pairs track's tip_integral kinked against the first-order kink functions
if(python_found)
  add_test(NAME tip_integral_kinked
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_kinked_tip.py ${LMP} ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
  set_tests_properties(tip_integral_kinked PROPERTIES LABELS static FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# a pre-crack's tip lines (brittle/crack, for pairs track): the exact ends,
# through restart and data files on 1 and 2 ranks, and the first advance from them
if(python_found AND MPIEXEC_EXECUTABLE)
  add_test(NAME precrack_tips
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_precrack_tips.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(precrack_tips PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# read_data without the fix keyword stops at the section's header line, which names the command
add_test(NAME data_file_needs_fix_keyword
  COMMAND ${LMP} -log none -in ${DECKS}/in.old_rows -var data ${CMAKE_CURRENT_SOURCE_DIR}/data
          -var file old-rows.data -var rewrite yes)
set_tests_properties(data_file_needs_fix_keyword PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: Unknown identifier in data file: 114 BRITTLE_BONDS lines, 6 slots per atom: read with 'read_data FILE fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS'")
# a damaged BRITTLE_BONDS section (sed expression applied to a data file of
# the old-rows fixture written again): read_data stops naming the problem
function(data_bad name edit regex)
  add_test(NAME data_file_bad_${name}
    COMMAND bash -c "'${LMP}' -log none -screen none -in '${DECKS}/in.data_bad' -var data '${CMAKE_CURRENT_SOURCE_DIR}/data' -var out bad_${name} && sed -i '${edit}' bad_${name}.data && '${LMP}' -log none -in '${DECKS}/in.data_bad' -var phase read -var out bad_${name}")
  set_tests_properties(data_file_bad_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
data_bad(intact "s/^zzz//" "data_bad: read without error")
data_bad(forces_line "s/^forces .*/forces maybe/"
  "ERROR: Bond brittle: line 'forces maybe' of the data file's BRITTLE_BONDS section is neither 'forces yes DIGEST' nor 'forces no'")
data_bad(number "s/^1 3 7 0 /1 3 7 x /"
  "ERROR: Bond brittle: line '1 3 7 x 1 3.1415926535897931' of the data file's BRITTLE_BONDS section is none of 'atom-ID 0 theta fx fy fz tx ty tz', 'atom-ID slot 0', 'atom-ID slot partner-ID flags l0 a0'")
data_bad(missing_forces "s/^1 0 \\([^ ]*\\) .*/1 0 \\1/"
  "ERROR: Bond brittle: line '1 0 0.00054588017419222488' of the data file's BRITTLE_BONDS section is none of")
data_bad(slot "s/^1 6 3 0 1 0/1 7 3 0 1 0/"
  "ERROR: Bond brittle: line '1 7 3 0 1 0' of the data file's BRITTLE_BONDS section names slot 7, beyond the 6 slots of its header line")
data_bad(atom "s/^5 0 /123456 0 /"
  "ERROR: Bond brittle: atom ID 123456 in the data file's BRITTLE_BONDS section is not an atom of the data file")
data_bad(count "s/^114 BRITTLE/113 BRITTLE/"
  "ERROR: Bond brittle: the data file's BRITTLE_BONDS section is incomplete or its header line wrong: 113 lines for 6 slots per atom should describe 15 atoms with 7 lines each, but 16 atoms have lines \\(atom 16 has 6\\)")
data_bad(duplicate "s/^2 3 3 0 /5 3 3 0 /"
  "ERROR: Bond brittle: the data file's BRITTLE_BONDS section is incomplete or its header line wrong: .*\\(atom 5 has 8\\)")
data_bad(header "s/^114 BRITTLE_BONDS lines, 6/114 BRITTLE_BONDS lines, six/"
  "ERROR: Bond brittle: cannot read the data file's header line '114 BRITTLE_BONDS lines, six slots per atom")
data_bad(dissipated "s/^dissipated .*/dissipated 1.5 2/"
  "ERROR: Bond brittle: line 'dissipated 1.5 2' of the data file's BRITTLE_BONDS section is not 'dissipated D P STEP'")
data_bad(released "s/^dissipated .*/released break/"
  "ERROR: Bond brittle: line 'released break' of the data file's BRITTLE_BONDS section is not 'released FIX-ID R'")
data_bad(boundary "s/^dissipated .*/boundary top 1 2 x 4/"
  "ERROR: Bond brittle: line 'boundary top 1 2 x 4' of the data file's BRITTLE_BONDS section is not 'boundary FIX-ID W P RX RY'")
data_bad(no_header "/BRITTLE_BONDS lines/d"
  "ERROR: Bond brittle: the data file has a BRITTLE_BONDS section, but read_data did not pass its header line to fix BRITTLE_STATE: use 'read_data FILE fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS'")
# pairs track's lines (written only under track) out of place or malformed
data_bad(tipline_without_track "s/^forces \\(.*\\)/forces \\1\\ntipline 1 2 0 0 0 0/"
  "ERROR: Bond brittle: line 'tipline 1 2 0 0 0 0' of the data file's BRITTLE_BONDS section is not 'tipline A B l0 l1 l2 l3' after a 'track N' line")
data_bad(track_line "s/^forces \\(.*\\)/forces \\1\\ntrack many/"
  "ERROR: Bond brittle: line 'track many' of the data file's BRITTLE_BONDS section is not 'track N'")
data_bad(reference_without_track "s/^5 0 /5 -1 0.5 0.5\\n5 0 /"
  "ERROR: Bond brittle: line '5 -1 0.5 0.5' of the data file's BRITTLE_BONDS section is none of")
# a data file read and written again at once: the same section, forces and digest included
add_test(NAME data_file_to_data_file
  COMMAND bash -c "'${LMP}' -log none -screen none -in '${DECKS}/in.data_bad' -var data '${CMAKE_CURRENT_SOURCE_DIR}/data' -var out again && '${LMP}' -log none -screen none -in '${DECKS}/in.data_bad' -var phase read -var out again -var again 1 && grep -q '^forces yes' again.data && diff <(sed -n '/^BRITTLE_BONDS #/,$p' again.data) <(sed -n '/^BRITTLE_BONDS #/,$p' again.again.data) && echo same-section")
set_tests_properties(data_file_to_data_file PROPERTIES PASS_REGULAR_EXPRESSION "same-section")
# a data file of more slots than the bond style has
add_test(NAME data_file_slots_refused
  COMMAND ${LMP} -log none -in ${DECKS}/in.old_rows -var data ${CMAKE_CURRENT_SOURCE_DIR}/data
          -var file old-rows.data -var rewrite yes -var slots 4 -var how "fix BRITTLE_STATE BRITTLE_BONDS BRITTLE_BONDS")
set_tests_properties(data_file_slots_refused PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: Bond brittle: the data file's BRITTLE_BONDS section holds 6 state slots per atom, bond_style brittle here has 4: use 'bond_style brittle slots 6' before read_data")

# pairs track's pieces against exact answers: MTS kink, interaction
# integral, the tracker's exits
add_executable(test_tip_rule test_tip_rule.cpp)
target_link_libraries(test_tip_rule PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_tip_rule PRIVATE -Wall -Wextra)
add_test(NAME tip_rule COMMAND test_tip_rule)
add_executable(test_young_branch test_young_branch.cpp)
target_link_libraries(test_young_branch PRIVATE brittledem GTest::gtest GTest::gtest_main)
target_compile_options(test_young_branch PRIVATE -Wall -Wextra)
add_test(NAME young_branch COMMAND test_young_branch)

# brittle/lattice (issue 19): the lattice it builds, rebuilt independently at
# four angles, both units and placements, on 1 and 2 ranks ...
if(python_found AND MPIEXEC_EXECUTABLE)
  add_test(NAME lattice_command
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_lattice_command.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(lattice_command PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
# ... the tension panel it builds is today's panel to the last digit ...
foreach(phi 0 PI/6)
  string(REPLACE "/" "_" tag ${phi})
  add_test(NAME lattice_command_panel_phi${tag}
    COMMAND bash -c "cd '${CMAKE_SOURCE_DIR}/examples/tension-panel' && a=$('${LMP}' -log none -in in.panel -var Ld 11 -var phi ${phi} -var build manual | grep 'all digits') && b=$('${LMP}' -log none -in in.panel -var Ld 11 -var phi ${phi} -var build command | grep 'all digits') && echo \"manual: $a\" && echo \"command: $b\" && /usr/bin/python3 -c \"import sys; a, b = float(sys.argv[1].split()[-1]), float(sys.argv[2].split()[-1]); r = abs(b / a - 1); print('relative difference', r); print('same Sigma_max' if r <= 1e-12 else 'FAIL')\" \"$a\" \"$b\"")
  set_tests_properties(lattice_command_panel_phi${tag} PROPERTIES
    PASS_REGULAR_EXPRESSION "same Sigma_max" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")
endforeach()
# ... and its refusals name the fault and the fix
function(lattice_bad name vars regex)
  add_test(NAME lattice_refuses_${name}
    COMMAND ${LMP} -log none -in ${DECKS}/in.lattice ${vars})
  set_tests_properties(lattice_refuses_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
lattice_bad(3d "-var;dim;3" "ERROR: Brittle/lattice: the lattice is 2D: it requires 'dimension 2'")
lattice_bad(no_diameter "-var;style;bond"
  "ERROR: Brittle/lattice: the atom style has no disk diameter, mass, spin or torque: use atom_style hybrid sphere bond")
lattice_bad(no_bonds "-var;style;sphere;-var;boxbonds;no;-var;bond;none"
  "ERROR: Brittle/lattice: the atom style has no bonds: use atom_style hybrid sphere bond")
lattice_bad(newton_bond "-var;newton;on"
  "ERROR: Brittle/lattice: bond style brittle requires newton_bond off: use 'newton on off'")
lattice_bad(no_bond_style "-var;bond;none" "ERROR: Brittle/lattice requires bond_style brittle")
lattice_bad(bonds_per_atom "-var;peratom;2"
  "ERROR: Brittle/lattice: the box holds 2 bonds per atom, a disk has 6: create the box with 'extra/bond/per/atom 6'")
lattice_bad(periodic "-var;bx;p" "ERROR: Brittle/lattice: the box is periodic in x or y")
lattice_bad(box_z "-var;zlo;-2" "ERROR: Brittle/lattice: the box's z range \\[-2, 0.5\\] must lie within \\(-d, d\\]")
lattice_bad(keyword "-var;args;speed 3" "ERROR: Brittle/lattice: unknown keyword speed")
lattice_bad(diameter "-var;args;d -1" "ERROR: Brittle/lattice: d = -1 must be > 0")
lattice_bad(density "-var;material;1e4 0.2 -2" "ERROR: Brittle/lattice: density = -2 must be > 0")
lattice_bad(nu "-var;material;1e4 0.4 2" "ERROR: Bond coeff brittle: nu = 0.4 is outside \\(-1, 1/3\\]")
lattice_bad(exclude_region "-var;args;exclude nothing" "ERROR: Brittle/lattice: exclude region nothing does not exist")
lattice_bad(two_placements "-var;args;centroid 0 0" "ERROR: Brittle/lattice: give one of disk X Y or centroid X Y, not both")
lattice_bad(missing_value "-var;args;phi" "ERROR: Brittle/lattice: keyword phi needs 1 value\\(s\\)")
lattice_bad(empty_region "-var;place;centroid 0 0;-var;R;0.1"
  "ERROR: Brittle/lattice: no disk centre of the lattice lies in region body outside the exclude region")

# compute brittle/pieces (issue 19): known cuts on 1, 2, 4 ranks, and a
# separating panel that fix halt stops at separation on 1 and 2 ranks
if(python_found AND MPIEXEC_EXECUTABLE)
  add_test(NAME pieces_stop_at_separation
    COMMAND ${python_found} ${CMAKE_CURRENT_SOURCE_DIR}/test_pieces.py ${LMP} ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
  set_tests_properties(pieces_stop_at_separation PROPERTIES FAIL_REGULAR_EXPRESSION "FAIL")
endif()
bad_input(pieces_no_form "-var;cmd;compute p all brittle/pieces"
  "ERROR: Illegal compute brittle/pieces command: expected 'compute ID group brittle/pieces groups G1 G2' or '... line x1 y1 x2 y2'")
bad_input(pieces_group "-var;cmd;compute p all brittle/pieces groups all nothing"
  "ERROR: Compute brittle/pieces: group nothing does not exist")
bad_input(pieces_line "-var;cmd;compute p all brittle/pieces line 1 2 1 2"
  "ERROR: Compute brittle/pieces: the line's two points coincide")

# timing crossing: the flight speed of a disk after rupture converges at second order in the check interval
brittle_gtest(test_crossing_time)
add_test(NAME crossing_time COMMAND test_crossing_time)
