cmake_minimum_required(VERSION 3.25)
project(flange VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FLANGE_BUILD_TESTS "Build the test suite" ON)
option(FLANGE_BUILD_BENCH "Build the benchmarks" ON)
option(FLANGE_WERROR "Treat warnings as errors" OFF)

include(cmake/FlangeHelpers.cmake)

# Third-party libraries: Debian packages only, nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 QUIET)
if(NOT EXISTS /usr/include/CLI/CLI.hpp AND NOT CLI11_FOUND)
  message(FATAL_ERROR "CLI11 not found (Debian package libcli11-dev)")
endif()
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Installed data directory (shipped profiles, vehicles, tracks).
set(FLANGE_DATA_DIR_INSTALL "${CMAKE_INSTALL_PREFIX}/share/flange")

add_subdirectory(formats)
add_subdirectory(profiles)
add_subdirectory(runtime)
add_subdirectory(tracks)
add_subdirectory(renders)
add_subdirectory(tools)

if(FLANGE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FLANGE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
