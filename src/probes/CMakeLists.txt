add_library(mps_probes pressure_probes.cpp probe_recorder.cpp series_file.cpp wave_gauges.cpp)
target_link_libraries(mps_probes PUBLIC mps_core mps_config mps_particles mps_mps)
