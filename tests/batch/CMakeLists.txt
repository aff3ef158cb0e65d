# The mathematics templated on T instantiated on xsimd batches (src/sgfpt/batch/simd.hpp, issue
# 20), for every SIMD target: batch_kernels.cpp is compiled once per target with that target's
# flags (and the project's, not the test files' -O0), and test_batch_math runs those this CPU has.
find_package(xsimd 8 REQUIRED)
# Its headers only: Debian's xsimd target also names xtl, a package it does not install.
add_library(sgfpt_xsimd INTERFACE)
target_include_directories(sgfpt_xsimd SYSTEM INTERFACE $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)

add_executable(test_batch_math test_batch_math.cpp)
# name | xsimd architecture | Isa | Target object | flags (,-separated)
set(SGFPT_BATCH_TARGETS
    "sse2|xsimd::sse2|sse2|kSse2|"
    "avx2|xsimd::fma3<xsimd::avx2>|fma3_avx2|kAvx2|-mavx2,-mfma"
    # GCC 12 warns inside its own avx512fintrin.h about xsimd's use of _mm512_undefined_pd.
    "avx512|xsimd::avx512f|avx512f|kAvx512|-mavx512f,-mfma,-Wno-maybe-uninitialized")
foreach(entry IN LISTS SGFPT_BATCH_TARGETS)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 arch)
  list(GET fields 2 isa)
  list(GET fields 3 object)
  list(GET fields 4 flags)
  string(REPLACE "," ";" flags "${flags}")
  add_library(sgfpt_batch_kernels_${name} OBJECT batch_kernels.cpp)
  target_compile_options(sgfpt_batch_kernels_${name} PRIVATE ${flags})
  target_compile_definitions(sgfpt_batch_kernels_${name} PRIVATE "SGFPT_BATCH_ARCH=${arch}"
                             SGFPT_BATCH_ISA=${isa} SGFPT_BATCH_TARGET=${object})
  target_link_libraries(sgfpt_batch_kernels_${name} PRIVATE sgfpt_core sgfpt_xsimd sgfpt_warnings)
  target_sources(test_batch_math PRIVATE $<TARGET_OBJECTS:sgfpt_batch_kernels_${name}>)
endforeach()
target_link_libraries(test_batch_math PRIVATE sgfpt_core sgfpt_xsimd GTest::gtest GTest::gtest_main
                                              sgfpt_warnings sgfpt_test_options)
gtest_discover_tests(test_batch_math DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
