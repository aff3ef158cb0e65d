# The floors of issue 19's process benchmarks (scripts/bench-process.sh runs them with hyperfine):
# an empty main, a main that prints through libstdc++, and the paper's fully soft run written by
# hand as one loop. They use no sgfpt library.
#
# They are compiled as sgfpt's Release build is, whatever this build's type: -O3 -DNDEBUG and
# nothing else, so that a sanitizer preset or the Python package's -fPIC cannot slow the floors
# down (or speed sgfpt up) in a comparison. These settings are this directory's only.
set(CMAKE_CXX_FLAGS "")
foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
  set(CMAKE_CXX_FLAGS_${config} "-O3 -DNDEBUG")
endforeach()
set(CMAKE_EXE_LINKER_FLAGS "")
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS "")

foreach(name empty_main cxx_main paper_loop)
  add_executable(bench_${name} ${name}.cpp)
  set_target_properties(bench_${name} PROPERTIES
    POSITION_INDEPENDENT_CODE OFF
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks/process)
endforeach()
