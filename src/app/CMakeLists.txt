add_executable(mpslosh main.cpp)
target_link_libraries(mpslosh PRIVATE mps_solver mps_config)
set_target_properties(mpslosh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
