# One GoogleTest executable with every unit test (unit_tests/**/ut_*.cpp), run on 1 and on 2 MPI ranks.
find_package(GTest REQUIRED)
file(GLOB_RECURSE HOTM_UT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ut_*.cpp)
add_executable(hotm_unit_tests unit_test_main.cpp ${HOTM_UT_SOURCES})
target_link_libraries(hotm_unit_tests PRIVATE hotm GTest::gtest)
target_compile_definitions(hotm_unit_tests PRIVATE HOTM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_compile_options(hotm_unit_tests PRIVATE -Wall -Wextra -Wno-unused-parameter)

hotm_add_mpi_test(unit_np1 NP 1 COMMAND $<TARGET_FILE:hotm_unit_tests> LABELS unit)
hotm_add_mpi_test(unit_np2 NP 2 COMMAND $<TARGET_FILE:hotm_unit_tests> LABELS "unit;mpi")

# The bad-input corpus: each input must fail with one clear message and the documented exit code, write nothing.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_inputs_np1
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_bad_inputs.py $<TARGET_FILE:hotm_exe>
          ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
add_test(NAME bad_inputs_np2
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/run_bad_inputs.py $<TARGET_FILE:hotm_exe>
          ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS} ${MPIEXEC_NUMPROC_FLAG} 2)
set_tests_properties(bad_inputs_np1 PROPERTIES LABELS "input;np1")
set_tests_properties(bad_inputs_np2 PROPERTIES LABELS "input;mpi;np2" PROCESSORS 2)
# Test plugins for the corpus' plugin cases: one with this HOTM's interface stamp, one with another stamp.
add_library(hotm_test_plugin MODULE core/plugins/ZeroFluxPlugin.cpp)
target_link_libraries(hotm_test_plugin PRIVATE hotm)
add_library(hotm_test_plugin_other_stamp MODULE core/plugins/ZeroFluxPlugin.cpp)
target_link_libraries(hotm_test_plugin_other_stamp PRIVATE hotm)
target_compile_definitions(hotm_test_plugin_other_stamp PRIVATE HOTM_INTERFACE_STAMP="0123456789abcdef")
add_dependencies(hotm_unit_tests hotm_test_plugin hotm_test_plugin_other_stamp)
set_tests_properties(bad_inputs_np1 bad_inputs_np2 PROPERTIES
  ENVIRONMENT "HOTM_TEST_PLUGIN_DIR=$<TARGET_FILE_DIR:hotm_test_plugin>;HOTM_LIBRARY=$<TARGET_FILE:hotm>")
# The plugin interface stamp is the hash of the interface headers, and the list of them is complete.
add_test(NAME plugin_interface_stamp
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/core/check_interface_stamp.py $<TARGET_FILE:hotm_exe>
          ${PROJECT_SOURCE_DIR}/packages/hotm)
set_tests_properties(plugin_interface_stamp PROPERTIES LABELS "plugin;core")

# Output read back by ParaView (pvpython, XDMF 3 reader): 1-rank and 2-rank runs identical by global id.
add_test(NAME xdmf_paraview_np1_vs_np2
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/io/run_xdmf_test.sh $<TARGET_FILE:hotm_exe> ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(xdmf_paraview_np1_vs_np2 PROPERTIES LABELS "io;mpi;np2" PROCESSORS 2)

# docs/input_reference.md is generated from the registries: it must match what this build prints.
add_test(NAME docs_input_reference_current
  COMMAND bash -c "set -o pipefail; '$<TARGET_FILE:hotm_exe>' --list-types-markdown | diff -u '${PROJECT_SOURCE_DIR}/docs/input_reference.md' - && echo 'docs/input_reference.md is current'")
set_tests_properties(docs_input_reference_current PROPERTIES LABELS docs)

# Runs that must stop with exit 6, one message naming the step and the cause, and the output written before
# kept (runs/run_stopped.sh): a prescribed motion that collapses the block in its second step (the states of
# steps 0 and 1 kept), and a thermal step the adaptive time-step control cannot rescue (GMRES allowed one
# iteration; the step halved six times down to the minimum; the initial state kept).
foreach(np 1 2)
  add_test(NAME unstable_run_np${np} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_stopped.sh
           unstable_motion.xml unstable_run 2 "run stopped at step 2: material point [0-9]* (body [0-9]*) has det(dF) = " --
           ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:hotm_exe>)
  add_test(NAME thermal_failure_run_np${np} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_stopped.sh
           thermal_failure.xml thermal_failure_run 1
           "run stopped at step 1 (t = 0.000e+00 s): the thermal solve failed: the linear solver (GMRES) did not converge in 1 iterations"
           "with a sub-step of 1.563e-06 s, and a smaller one would be below Minimum Time Step = 1.000e-06 s" --
           ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:hotm_exe>)
endforeach()
set_tests_properties(unstable_run_np1 PROPERTIES LABELS "runs;np1")
set_tests_properties(unstable_run_np2 PROPERTIES LABELS "runs;mpi;np2" PROCESSORS 2)
set_tests_properties(thermal_failure_run_np1 PROPERTIES LABELS "runs;thermal;np1")
set_tests_properties(thermal_failure_run_np2 PROPERTIES LABELS "runs;thermal;mpi;np2" PROCESSORS 2)

# The implicit thermal step conserves energy (flux, convection, radiation, latent heat; then with a prescribed
# temperature, a volumetric source and adaptive sub-steps; then through Krylov failures the adaptive control
# recovers from; then the super-Gaussian beam on a hatching path, the Gaussian on a CSV path and the uniform
# flux, each module's heat against its parameters), on 1 and 2 ranks.
foreach(case energy_balance:energy_run energy_balance_bc:energy_bc_run krylov_recovery:krylov_recovery_run
             flux_plugins:flux_plugins_run)
  string(REPLACE ":" ";" parts ${case})
  list(GET parts 0 xml)
  list(GET parts 1 rundir)
  foreach(np 1 2)
    add_test(NAME thermal_${xml}_np${np} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/thermal/run_energy.sh ${xml}.xml ${rundir}
             ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:hotm_exe>)
  endforeach()
  set_tests_properties(thermal_${xml}_np1 PROPERTIES LABELS "thermal;np1")
  set_tests_properties(thermal_${xml}_np2 PROPERTIES LABELS "thermal;mpi;np2" PROCESSORS 2)
endforeach()
# What the two adaptive cases must have done on the way: sub-steps rejected for their temperature change, and
# Krylov failures retried with half the step.
foreach(np 1 2)
  set_tests_properties(thermal_energy_balance_bc_np${np} PROPERTIES
                       ENVIRONMENT "EXPECT_LOG=thermal sub-step of .* rejected (the temperature changed by")
  set_tests_properties(thermal_flux_plugins_np${np} PROPERTIES ENVIRONMENT "EXTRA_CHECK=check_flux_plugins.py")
  set_tests_properties(thermal_krylov_recovery_np${np} PROPERTIES
                       ENVIRONMENT "EXPECT_LOG=rejected (the thermal solve failed: the linear solver (GMRES) did not converge in 12 iterations")
endforeach()

# Two operators against each other (thermal/run_compare.sh): the assembled Jacobian with Ifpack2 (symmetric
# Gauss-Seidel, CG) against the matrix-free one, both without the integration correction (the assembled Jacobian
# has none). Each must give the other's history to the Newton tolerance and conserve energy, on 1 and 2 ranks.
# And the surface loads selected by Gmsh node sets against the same loads selected by boxes.
foreach(variant Assembled:assembled_operator:energy_balance.xml:energy_run
                NodeSets:node_sets:node_sets.xml:node_sets_run)
  string(REPLACE ":" ";" parts ${variant})
  list(GET parts 0 mode)
  list(GET parts 1 name)
  list(GET parts 2 input)
  list(GET parts 3 rundir)
  foreach(np 1 2)
    add_test(NAME thermal_${name}_np${np} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/thermal/run_compare.sh
             ${input} ${rundir} ${mode}
             ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:hotm_exe>)
  endforeach()
  set_tests_properties(thermal_${name}_np1 PROPERTIES LABELS "thermal;np1")
  set_tests_properties(thermal_${name}_np2 PROPERTIES LABELS "thermal;mpi;np2" PROCESSORS 2)
endforeach()

# The main job's input (xml_inputs/examples/laser_track_on_powder.xml), shortened, on 1 and 2 ranks.
add_test(NAME laser_example_np1_np2
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_laser_example.py
          ${PROJECT_SOURCE_DIR}/xml_inputs/examples/laser_track_on_powder.xml $<TARGET_FILE:hotm_exe> ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(laser_example_np1_np2 PROPERTIES LABELS "runs;mpi;np2" PROCESSORS 2)
# The main job (xml_inputs/examples/laser_track_melt.xml, with mechanics) for its first 12 us on 2 ranks: it runs
# (~380 explicit steps, 16 s), melts, closes its heat balance and writes the melt-pool metrics.
add_test(NAME main_job_melt_np2
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_laser_example.py --final-time 1.2e-5 --ranks 2
          ${PROJECT_SOURCE_DIR}/xml_inputs/examples/laser_track_melt.xml $<TARGET_FILE:hotm_exe> ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(main_job_melt_np2 PROPERTIES LABELS "runs;mpi;np2;mechanics" PROCESSORS 2)

# Explicit mechanics: an elastic column under gravity on 1 and 2 ranks (energy balance, rank agreement).
add_test(NAME mechanics_gravity_column COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mechanics/check_column.py
         $<TARGET_FILE:hotm_exe> ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(mechanics_gravity_column PROPERTIES LABELS "runs;mpi;np2;mechanics" PROCESSORS 2 TIMEOUT 900)

# The meshed powder bed example (xml_inputs/examples/powder_bed_meshed.xml): --check and five thermal steps, one
# body per particle plus the substrate in the run log.
add_test(NAME powder_bed_meshed_example
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mesh/run_powder_bed_example.sh $<TARGET_FILE:hotm_exe>
          ${PROJECT_SOURCE_DIR}/xml_inputs/examples/powder_bed_meshed.xml)
set_tests_properties(powder_bed_meshed_example PROPERTIES LABELS "runs;mesh;np1")
# The laser example's variant with its bed from the "Powder Bed" geometry: the input and its mesh are valid.
add_test(NAME laser_track_on_powder_bed_check
  COMMAND $<TARGET_FILE:hotm_exe> --check ${PROJECT_SOURCE_DIR}/xml_inputs/examples/laser_track_on_powder_bed.xml)
set_tests_properties(laser_track_on_powder_bed_check PROPERTIES LABELS "runs;mesh;np1"
                     PASS_REGULAR_EXPRESSION "6 bodies, 2 regions" FAIL_REGULAR_EXPRESSION "error")
# The powder generator's bad inputs (unit_tests/bad_inputs/powder, written by make_corpus.py) through hotm-powder.
add_test(NAME bad_inputs_powder
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/powder/run_powder_bad_inputs.py $<TARGET_FILE:hotm_powder>
          ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/powder)
set_tests_properties(bad_inputs_powder PROPERTIES LABELS "input;np1;powder")
# Checkpoint/restart and signals (unit_tests/runs/run_restart.py, docs/restart.md): bit-identical continuation on the
# same rank count (thermal: after SIGKILL and SIGTERM; mechanics: after Maximum Steps), 1 -> 2 ranks within the
# stated tolerance, SIGTERM/SIGUSR2 through mpirun.
add_test(NAME restart_thermal_np1
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_restart.py thermal 1 sigkill,sigterm,refuse
          $<TARGET_FILE:hotm_exe> ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(restart_thermal_np1 PROPERTIES LABELS "runs;restart;np1" TIMEOUT 600)
add_test(NAME restart_thermal_np2
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_restart.py thermal 2 sigterm,ranks
          $<TARGET_FILE:hotm_exe> ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(restart_thermal_np2 PROPERTIES LABELS "runs;restart;mpi;np2" PROCESSORS 2 TIMEOUT 900)
# Signals sent to mpirun itself (SIGUSR2: exit 7; SIGTERM: Open MPI's delayed forwarding, exit 1): long, not CI.
add_test(NAME restart_signals_mpirun
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_restart.py thermal 2 mpirun
          $<TARGET_FILE:hotm_exe> ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(restart_signals_mpirun PROPERTIES LABELS "runs;restart;mpi;np2;long" PROCESSORS 2 TIMEOUT 900)
foreach(np 1 2)
  add_test(NAME restart_mechanics_np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_restart.py mechanics ${np} same
            $<TARGET_FILE:hotm_exe> ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
endforeach()
set_tests_properties(restart_mechanics_np1 PROPERTIES LABELS "runs;restart;mechanics;np1" TIMEOUT 600)
set_tests_properties(restart_mechanics_np2 PROPERTIES LABELS "runs;restart;mechanics;mpi;np2" PROCESSORS 2 TIMEOUT 900)

# The "Powder Bed" geometry's Generator path: a small bed drawn (with satellites and irregular particles), compacted
# by DEM and meshed in one `hotm --check`; particle count, packing density and one body per particle checked.
add_test(NAME powder_bed_generated_check
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/powder/run_generated_bed_check.py $<TARGET_FILE:hotm_exe>
          ${CMAKE_CURRENT_SOURCE_DIR}/powder/powder_bed_generated_check.xml)
set_tests_properties(powder_bed_generated_check PROPERTIES LABELS "runs;mesh;np1;powder")
# The paper's sec. 4.2 bed (xml_inputs/examples/powder_bed_paper_4_2.xml) generated and written by hotm-powder.
add_test(NAME powder_bed_paper_4_2_example
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/powder/run_paper_bed_example.py $<TARGET_FILE:hotm_powder>
          ${PROJECT_SOURCE_DIR}/xml_inputs/examples/powder_bed_paper_4_2.xml)
set_tests_properties(powder_bed_paper_4_2_example PROPERTIES LABELS "runs;np1;powder")
# Seizing contact (docs/contact.md): a restart after the bodies have seized is bit-identical on the same ranks.
foreach(np 1 2)
  add_test(NAME restart_contact_np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_restart.py contact ${np} same
            $<TARGET_FILE:hotm_exe> ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
endforeach()
set_tests_properties(restart_contact_np1 PROPERTIES LABELS "runs;restart;contact;np1" TIMEOUT 600)
set_tests_properties(restart_contact_np2 PROPERTIES LABELS "runs;restart;contact;mpi;np2" PROCESSORS 2 TIMEOUT 900)
# SIGTERM/SIGINT to hotm-mpirun (Open MPI's mpirun alone exits 1 on them): exit 7, the log line, readable output,
# on 1 and 2 ranks; and a second run into a directory a run in set-up holds: exit 5 at once (run_stop_and_lock.py).
add_test(NAME mpirun_stop_signals
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_stop_and_lock.py stop $<TARGET_FILE:hotm_exe>
          $<TARGET_FILE_DIR:hotm_exe>/hotm-mpirun ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(mpirun_stop_signals PROPERTIES LABELS "runs;restart;mpi;np2" PROCESSORS 2 TIMEOUT 600)
add_test(NAME run_directory_concurrent
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/runs/run_stop_and_lock.py lock $<TARGET_FILE:hotm_exe>
          $<TARGET_FILE_DIR:hotm_exe>/hotm-mpirun ${PROJECT_SOURCE_DIR} ${HOTM_MPIEXEC} ${HOTM_MPI_FLAGS})
set_tests_properties(run_directory_concurrent PROPERTIES LABELS "runs;io;np1" TIMEOUT 300)
