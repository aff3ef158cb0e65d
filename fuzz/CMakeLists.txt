# libFuzzer targets (issue 8), configured by the `fuzz` preset (clang++-14, SGFPT_FUZZ=ON): the
# root CMakeLists.txt then builds the libraries and this directory only. Every translation unit
# is instrumented by the preset's -fsanitize=fuzzer-no-link,address,undefined; the fuzzers link
# libFuzzer's main. scripts/fuzz.sh builds, seeds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SGFPT_FUZZ needs clang (libFuzzer): use the `fuzz` preset (clang++-14)")
endif()

# suite_runner.cpp (in sgfpt_experiment) uses OpenMP; cmake/suite.cmake, which links it in the
# normal build, is not reached here.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(sgfpt_experiment PRIVATE OpenMP::OpenMP_CXX)

foreach(target fuzz_descriptor fuzz_suite)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sgfpt_experiment sgfpt_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the seed corpora (experiments/ and the bad cases of tests/) into a directory.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE sgfpt_experiment sgfpt_warnings)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fuzz_make_seeds PRIVATE SGFPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
