# Regression tests: the real executable on small cases under mpirun -np 2, checked by
# scripts/check_run.py against analytic values (hydrostatics) with stated tolerances, and the
# error contract (one line, exit status 1) on bad input.
set(MPS_CHECK ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_run.py)
set(RUN_DIR ${PROJECT_BINARY_DIR}/regression-runs)

add_test(NAME regression-np2-hydrostatic-coarse
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} hydrostatic --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/hydrostatic_coarse.yaml --out ${RUN_DIR}/hydrostatic_coarse)
set_tests_properties(regression-np2-hydrostatic-coarse PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)

# The PPE source must not depend on the step length (issue 10): still water's first step against
# rho g (d - z), and a last step cut to 0.9, 0.7 and 0.5 dt against the uncut run within 3 %.
# At commit b452371 the first step read +83 % and the cut steps -16, -70 and -100 %. With
# mps.surface_condition half_layer the first step is held to 3 % (measured -1.9 % at 4.01 l0,
# -0.5 % at 2.1 l0 since the wall at the water line is completed; a742f0c had no such option,
# and its paper's condition reads +3.6 %).
add_test(NAME regression-np2-dt-change
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} dtchange --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/hydrostatic_coarse.yaml --out ${RUN_DIR}/dt_change)
set_tests_properties(regression-np2-dt-change PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)

# Eq. 8's model choices reach the step (mps.divergence_relaxation, mps.source_divergence): each
# choice gives another still-water pressure history, and every one stays within 1 % of
# rho g (d - z). A build whose oldDivergenceTime ignored the choice failed it (0.000 Pa apart).
add_test(NAME regression-np2-model-choices
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} choices --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/hydrostatic_coarse.yaml --out ${RUN_DIR}/model_choices)
set_tests_properties(regression-np2-model-choices PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 300)

# output.energy_budget (issue 12): the terms add up to the energy's change at every step, and a
# restart continues the budget.
add_test(NAME regression-np2-energy-budget
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} energy --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/free_decay_coarse.yaml --out ${RUN_DIR}/energy_budget)
set_tests_properties(regression-np2-energy-budget PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)

add_test(NAME regression-np2-bad-input
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} errors --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/hydrostatic_coarse.yaml --out ${RUN_DIR}/errors)
set_tests_properties(regression-np2-bad-input PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 300)

# The stress subset (issue 13, docs/stability.md) that does not depend on machine speed: a
# resonant run at twice its dt, one at twenty times its dt that needs retries, a forced blow-up.
add_test(NAME regression-np2-stress
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} stress --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/multidof_A_coarse.yaml --out ${RUN_DIR}/stress)
set_tests_properties(regression-np2-stress PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)

add_test(NAME regression-np2-sway-vs-np1-reference
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} reference --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/sway_kanglee_coarse.yaml --out ${RUN_DIR}/sway_reference
                 --reference ${PROJECT_SOURCE_DIR}/tests/data/sway_kanglee_coarse_0.3s_np1_probes.csv
                 "--run-options=-time_end 0.3")
set_tests_properties(regression-np2-sway-vs-np1-reference PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)

# The same sway run driven by motion.file (200 Hz samples of its harmonic, cubic spline) against
# the same 1-rank reference: measured 0.019 Pa apart over the 0.3 s.
add_test(NAME regression-np2-sway-motion-file
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} reference --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/sway_kanglee_coarse.yaml --out ${RUN_DIR}/sway_motion_file
                 --reference ${PROJECT_SOURCE_DIR}/tests/data/sway_kanglee_coarse_0.3s_np1_probes.csv
                 "--run-options=-time_end 0.3 -motion_surge_amplitude 0 -motion_file ${PROJECT_SOURCE_DIR}/tests/data/sway_surge_sine_200Hz.csv")
set_tests_properties(regression-np2-sway-motion-file PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)

# Output: HDF5 + XDMF checked against each other, read by ParaView, restart and signals
# (scripts/check_output.py needs Debian's python3 with numpy and h5py).
set(MPS_OUTPUT_CHECK /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_output.py)
set(MPS_OUTPUT_ARGS --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                    --case ${PROJECT_SOURCE_DIR}/cases/sway_kanglee_coarse.yaml)
foreach(mode xdmf restart signal kill)
  add_test(NAME regression-np2-output-${mode}
           COMMAND ${MPS_OUTPUT_CHECK} ${mode} ${MPS_OUTPUT_ARGS} --out ${RUN_DIR}/output_${mode})
  set_tests_properties(regression-np2-output-${mode} PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)
endforeach()
# A restart whose next steps repartition: the load balance must weigh the work as the
# uninterrupted run does (the wall's "near the water" flag is in the checkpoint). The dam break's
# front moves from the first step, so with these options every fifth step repartitions; the
# build before the flag was checkpointed (8fab2de) fails the bitwise check.
add_test(NAME regression-np2-output-restart-rebalance
         COMMAND ${MPS_OUTPUT_CHECK} restart --exe $<TARGET_FILE:mpslosh>
                 --mpirun ${MPIEXEC_EXECUTABLE} --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml
                 --out ${RUN_DIR}/output_restart_rebalance --expect-repartition
                 "--run-options=-parallel_rebalance_interval 5 -parallel_rebalance_threshold 1.0001")
set_tests_properties(regression-np2-output-restart-rebalance PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)
find_program(MPS_PVPYTHON pvpython)
if(MPS_PVPYTHON)
  # the sway case in the tank frame (output.frame tank): ParaView's points are the HDF5 positions as they are
  add_test(NAME regression-np2-output-paraview
           COMMAND ${MPS_OUTPUT_CHECK} paraview ${MPS_OUTPUT_ARGS} --pvpython ${MPS_PVPYTHON}
                   --out ${RUN_DIR}/output_paraview "--run-options=-output_frame tank")
  set_tests_properties(regression-np2-output-paraview PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)
  # a rolling case in the earth frame (the default): ParaView's particles and tank corners are the
  # tank-frame positions moved by the last output's pose (the tank turned 2.5 deg at 0.2 s)
  add_test(NAME regression-np2-output-paraview-roll
           COMMAND ${MPS_OUTPUT_CHECK} paraview --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                   --case ${PROJECT_SOURCE_DIR}/cases/roll_delorme_coarse.yaml --pvpython ${MPS_PVPYTHON}
                   --out ${RUN_DIR}/output_paraview_roll --time-end 0.2 --every 0.05)
  set_tests_properties(regression-np2-output-paraview-roll PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)
  # 2D: ParaView reads the particles in one x-z plane and the tank as a quadrilateral
  add_test(NAME regression-np2-plane-output-paraview
           COMMAND ${MPS_OUTPUT_CHECK} paraview --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                   --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml --pvpython ${MPS_PVPYTHON}
                   --out ${RUN_DIR}/plane_output_paraview "--run-options=-tank_dimensions 2")
  set_tests_properties(regression-np2-plane-output-paraview PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)
else()
  message(STATUS "pvpython not found: the ParaView reader test is left out (scripts/install-deps.sh installs it)")
endif()

# A validation case as a regression (measured with mpslosh_py.metrics.impact_figures, as scripts/validate.py
# measures: numpy, hence Debian's /usr/bin/python3): the coarse SPHERIC Test 10 run's second Sensor-1 impact: its
# impulse, 5 ms envelope maximum and centroid time within the stored bands (the .json gives the
# spread of five runs that differ by round-off; the single largest sample moved from 2186 to 3863 Pa
# among them, so it is printed, not checked). Regenerate with scripts/make_impact_reference.py.
add_test(NAME regression-np2-spheric10-impact
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_run.py peak --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/roll_spheric10_coarse.yaml --out ${RUN_DIR}/spheric10_peak
                 --reference ${PROJECT_SOURCE_DIR}/tests/data/roll_spheric10_coarse_impact.json)
set_tests_properties(regression-np2-spheric10-impact PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 900)

# 2D runs (tank.dimensions 2, the x-z plane): still water within 1 % of rho g (d - z) on 2 ranks
# (measured -0.12 % over 0.3-0.6 s); the dam break on 1, 2 and 3 ranks (oversubscribed), which
# repartitions 9 times to 0.5 s, every probe sample within 1 Pa of the 1-rank run's (measured 0.001 Pa,
# the probe file's last digit, at ksp_rtol 1e-12); and a 2-rank restart through repartitions, bitwise.
add_test(NAME regression-np2-plane-hydrostatic
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} hydrostatic --ranks 2 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/hydrostatic_coarse.yaml --out ${RUN_DIR}/plane_hydrostatic
                 --tolerance 0.01 "--run-options=-tank_dimensions 2")
set_tests_properties(regression-np2-plane-hydrostatic PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 300)
add_test(NAME regression-plane-rank-invariance
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} ranks --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml --out ${RUN_DIR}/plane_ranks --pa-tolerance 1
                 "--run-options=-tank_dimensions 2 -time_end 0.5 -probes_left 0,0.175,0.0375 -ppe_ksp_rtol 1e-12")
set_tests_properties(regression-plane-rank-invariance PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)
add_test(NAME regression-np2-plane-restart
         COMMAND ${MPS_OUTPUT_CHECK} restart --exe $<TARGET_FILE:mpslosh>
                 --mpirun ${MPIEXEC_EXECUTABLE} --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml
                 --out ${RUN_DIR}/plane_restart --expect-repartition
                 "--run-options=-tank_dimensions 2 -parallel_rebalance_interval 5 -parallel_rebalance_threshold 1.0001")
set_tests_properties(regression-np2-plane-restart PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 300)

# Full steps on 3 and 4 ranks (oversubscribed), where not every rank is a neighbour of every
# other: the 3D dam break on 1/2/3/4 ranks to 0.2 s (3 repartitions on 3 and 4 ranks), every probe
# sample within 1 Pa of the 1-rank run's (measured 0.000 Pa, the probe file's last digit, at
# ksp_rtol 1e-12); a restart on 4 ranks through repartitions, bitwise; and steps that repartition
# (every step) and fail (dt 8e-3 s, 2.4 times the calm limit) taken again at half their dt on
# 4 ranks: a retry must restore the owner map with the particles. The build before the retry
# restored it (b53857d) fails the last one: a later step migrates under the failed step's map and
# stops with "MigrationPlan::build: particle ... moved to rank 1, which is not a neighbour of rank 2".
add_test(NAME regression-rank-invariance-1-to-4
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} ranks --rank-list 1,2,3,4 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml --out ${RUN_DIR}/ranks_1_to_4 --pa-tolerance 1
                 "--run-options=-time_end 0.2 -probes_left 0,0.175,0.0375 -ppe_ksp_rtol 1e-12")
set_tests_properties(regression-rank-invariance-1-to-4 PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)
add_test(NAME regression-np4-restart
         COMMAND ${MPS_OUTPUT_CHECK} restart --ranks 4 --exe $<TARGET_FILE:mpslosh>
                 --mpirun ${MPIEXEC_EXECUTABLE} --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml
                 --out ${RUN_DIR}/np4_restart --expect-repartition
                 "--run-options=-parallel_rebalance_interval 5 -parallel_rebalance_threshold 1.0001")
set_tests_properties(regression-np4-restart PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)
add_test(NAME regression-np4-retry-after-repartition
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} retry --ranks 4 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/dam_break_coarse.yaml --out ${RUN_DIR}/np4_retry
                 "--run-options=-parallel_rebalance_interval 1 -parallel_rebalance_threshold 1.01 -time_dt 8e-3 -time_courant 0 -time_end 0.5")
set_tests_properties(regression-np4-retry-after-repartition PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 600)

# -dry_run: the case set up without a step or a file; its JSON counts equal a one-step run's
# summary.json (3 ranks) and its per-rank counts add up.
add_test(NAME regression-dry-run
         COMMAND ${CMAKE_COMMAND} -E env ${MPS_TEST_ENV}
                 ${MPS_CHECK} dryrun --ranks 3 --mpirun ${MPIEXEC_EXECUTABLE} --exe $<TARGET_FILE:mpslosh>
                 --case ${PROJECT_SOURCE_DIR}/cases/sway_kanglee_coarse.yaml --out ${RUN_DIR}/dry_run)
set_tests_properties(regression-dry-run PROPERTIES LABELS regression PROCESSORS 2 TIMEOUT 300)

# scripts/estimate.py counts particles as src/motion/tank_lattice.cpp lays them out: checked
# against the executable's own counts (one step on 1 rank of five lattices).
add_test(NAME regression-estimate-counts
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/python/check_estimate_counts.py
                 --exe $<TARGET_FILE:mpslosh> --mpirun ${MPIEXEC_EXECUTABLE} --out ${RUN_DIR}/estimate_counts)
set_tests_properties(regression-estimate-counts PROPERTIES LABELS regression PROCESSORS 1 TIMEOUT 600)
