# The mathematics templated on T instantiated on xsimd batches (src/sgfpt/batch/simd.hpp, issue
# 20), for every SIMD target: batch_kernels.cpp is compiled once per target with that target's
# flags (and the project's, not the test files' -O0), and test_batch_math runs those this CPU has.
add_executable(test_batch_math test_batch_math.cpp)
sgfpt_batch_target(${CMAKE_CURRENT_SOURCE_DIR}/batch_kernels.cpp sgfpt_batch_kernels test_batch_math)
target_link_libraries(test_batch_math PRIVATE sgfpt_core sgfpt_xsimd GTest::gtest GTest::gtest_main
                                              sgfpt_warnings sgfpt_test_options)
gtest_discover_tests(test_batch_math DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The batch engine against the scalar engine, on every compiled target this CPU runs.
add_executable(test_batch_engine test_batch_engine.cpp)
target_link_libraries(test_batch_engine PRIVATE sgfpt_batch sgfpt_io GTest::gtest GTest::gtest_main
                                                sgfpt_warnings sgfpt_test_options)
gtest_discover_tests(test_batch_engine DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# A target's object must define no weak function (an inline function, a template instantiation)
# that is not over its own architecture: the linker keeps one copy of each, and a baseline caller
# linked to one compiled with AVX-512 would fault on a CPU without it (no_shared_code.sh).
foreach(prefix sgfpt_batch_target sgfpt_batch_kernels)
  set(objects "")
  foreach(entry IN LISTS SGFPT_BATCH_TARGETS)
    string(REPLACE "|" ";" fields "${entry}")
    list(GET fields 0 name)
    list(APPEND objects $<TARGET_OBJECTS:${prefix}_${name}>)
  endforeach()
  add_test(NAME batch.no_shared_code.${prefix} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/no_shared_code.sh ${CMAKE_NM} ${objects})
endforeach()
