add_library(mps_core communicator.cpp error.cpp)
target_include_directories(mps_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(mps_core PUBLIC MPI::MPI_CXX mps_warnings)
