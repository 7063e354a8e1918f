# Case configuration: reads the PETSc options database (the case YAML plus the command
# line) into one validated, read-only CaseConfig. Uses PETSc for its options database only, and
# nlohmann/json for the key table's JSON.
add_library(mps_config case_config.cpp case_key.cpp motion_table.cpp option_reader.cpp yaml_precheck.cpp)
target_link_libraries(mps_config PUBLIC mps_core PkgConfig::PETSc PRIVATE PkgConfig::YAML nlohmann_json::nlohmann_json)
