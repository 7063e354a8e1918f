# The time stepper: the MPS step written as the algorithm, plus run statistics and reports.
# Uses PETSc for log stages (-log_view) only; the KSP stays inside ppe/. summary.json is written
# and read with nlohmann/json.
add_library(mps_solver simulation_run.cpp time_stepper.cpp time_step_controller.cpp energy_budget.cpp memory_estimate.cpp run_statistics.cpp stage_timers.cpp)
target_link_libraries(mps_solver PUBLIC mps_core mps_config mps_particles mps_motion mps_neighbor mps_parallel
                                        mps_mps mps_ppe mps_probes mps_output PkgConfig::PETSc
                                 PRIVATE nlohmann_json::nlohmann_json)
