cmake_minimum_required(VERSION 3.25)
project(sgfpt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
# -O3 but never -ffast-math: it would change the paper's arithmetic.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(SGFPT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SGFPT_NATIVE "Compile for this machine's CPU (-march=native)" OFF)
option(SGFPT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SGFPT_FUZZ "Build only the libFuzzer targets of fuzz/ (clang; preset fuzz)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

add_library(sgfpt_warnings INTERFACE)
target_compile_options(sgfpt_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(SGFPT_NATIVE)
  target_compile_options(sgfpt_warnings INTERFACE -march=native)
endif()

add_subdirectory(integrators)  # SUNDIALS CVODE/ARKODE wrappers (target sgfpt_sundials)

# The core: mathematics only (no JSON, files, threads).
add_library(sgfpt_core
  src/sgfpt/params.cpp
  src/sgfpt/registry.cpp
  src/sgfpt/builtins.cpp
  src/sgfpt/sigmoid/fixed_point.cpp
  src/sgfpt/law/law.cpp
  src/sgfpt/law/fpt.cpp
  src/sgfpt/sundials_stepper.cpp
  src/sgfpt/simulation.cpp
)
target_include_directories(sgfpt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sgfpt_core PUBLIC Eigen3::Eigen sgfpt_sundials PRIVATE sgfpt_warnings)

# Descriptors, result writers: the only code that knows JSON and files.
# Every .cpp of src/experiment belongs to it.
file(GLOB SGFPT_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/experiment/*.cpp)
add_library(sgfpt_experiment ${SGFPT_EXPERIMENT_SOURCES})
target_link_libraries(sgfpt_experiment PUBLIC sgfpt_core nlohmann_json::nlohmann_json fmt::fmt PRIVATE sgfpt_warnings)
# The version goes into output markers and --version.
set_source_files_properties(src/experiment/output_dir.cpp PROPERTIES COMPILE_DEFINITIONS SGFPT_VERSION="${PROJECT_VERSION}")
find_package(PkgConfig REQUIRED)  # fuzzylite: FLL/FIS files (issue 7); an imported target, so its headers are SYSTEM includes
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
target_link_libraries(sgfpt_experiment PUBLIC PkgConfig::FUZZYLITE)

if(SGFPT_FUZZ)  # the libraries and fuzz/ only: no CLI, tests or benchmarks (issue 8)
  add_subdirectory(fuzz)
  return()
endif()

# Each subcommand is a src/cli/cmd_*.cpp that registers itself.
file(GLOB SGFPT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(sgfpt ${SGFPT_CLI_SOURCES})
target_link_libraries(sgfpt PRIVATE sgfpt_experiment CLI11::CLI11 sgfpt_warnings)

if(SGFPT_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()

if(SGFPT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Experiment suites: OpenMP, optional MPI (issue 4).
include(cmake/suite.cmake)
