cmake_minimum_required(VERSION 3.20)
project(mpslosh VERSION 0.1.0 LANGUAGES C CXX)

option(MPS_ENABLE_TESTING "Build the Catch2 unit, MPI and regression tests" ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSc REQUIRED IMPORTED_TARGET PETSc)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(nlohmann_json 3.2 REQUIRED)

# Every module gets the same warnings; each module's CMakeLists states its links,
# which are the only dependencies it may have (see ARCHITECTURE.md).
add_library(mps_warnings INTERFACE)
target_compile_options(mps_warnings INTERFACE -Wall -Wextra -Wpedantic)
target_compile_features(mps_warnings INTERFACE cxx_std_17)

add_subdirectory(src)

if(MPS_ENABLE_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
