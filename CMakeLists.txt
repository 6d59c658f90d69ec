cmake_minimum_required(VERSION 3.25)
project(accelcal VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Calibration of precision accelerometers in the Earth's gravity field")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ACCELCAL_BUILD_TESTS "Build the test suite" ON)
option(ACCELCAL_BUILD_BENCH "Build the benchmarks" ON)
option(ACCELCAL_BUILD_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(ACCELCAL_WERROR "Treat warnings as errors" ON)

# ccache, where installed, keeps the three builds of a CI run (Release, sanitizers, fuzz) and
# repeated runs from compiling the same translation unit twice.
find_program(ACCELCAL_CCACHE ccache)
if(ACCELCAL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ACCELCAL_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AccelcalModule)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(UDUNITS2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PQXX REQUIRED IMPORTED_TARGET libpqxx)

add_subdirectory(src)
add_subdirectory(apps/accelcal)
include(AccelcalInstall)
if(ACCELCAL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(ACCELCAL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(ACCELCAL_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
