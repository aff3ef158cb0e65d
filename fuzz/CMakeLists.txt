# libFuzzer targets (issue 8), configured by the `fuzz` preset (clang++-14, SGFPT_FUZZ=ON): the
# root CMakeLists.txt then builds the libraries and this directory only. Every translation unit
# is instrumented by the preset's -fsanitize=fuzzer-no-link,address,undefined; the fuzzers link
# libFuzzer's main. scripts/fuzz.sh builds, seeds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SGFPT_FUZZ needs clang (libFuzzer): use the `fuzz` preset (clang++-14)")
endif()

# fuzz_entry.hpp: the descriptor (sgfpt_io) and suite (sgfpt_suite) parsers.
foreach(target fuzz_descriptor fuzz_suite)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sgfpt_suite sgfpt_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# Writes the seed corpora (experiments/ and the bad cases of tests/) into a directory.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE sgfpt_io sgfpt_warnings)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(fuzz_make_seeds PRIVATE SGFPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
