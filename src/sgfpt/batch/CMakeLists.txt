# The batch engine (namespace sgfpt::batch, issue 20; docs/batch.md): batch.cpp with the project's
# flags, and batch_target.cpp once per SIMD target with that target's flags. Only the Target
# object of a target's file has external linkage, and the test batch.no_shared_code checks that
# its object holds no function a baseline caller could be linked to.
find_package(xsimd 8 REQUIRED)
# Its headers only: Debian's xsimd target also names xtl, a package it does not install.
# Read here: the imported target is seen in this directory only, sgfpt_xsimd everywhere.
get_target_property(SGFPT_XSIMD_INCLUDE xsimd INTERFACE_INCLUDE_DIRECTORIES)
add_library(sgfpt_xsimd INTERFACE)
target_include_directories(sgfpt_xsimd SYSTEM INTERFACE ${SGFPT_XSIMD_INCLUDE})

# name | xsimd architecture | Target object | flags (,-separated). Baseline first, widest last
# (batch.cpp's compiled_targets() and best_target() follow this order).
set(SGFPT_BATCH_TARGETS
    "sse2|xsimd::sse2|kSse2|"
    "avx2|xsimd::fma3<xsimd::avx2>|kAvx2|-mavx2,-mfma"
    # GCC 12 warns inside its own avx512fintrin.h about xsimd's use of _mm512_undefined_pd.
    "avx512|xsimd::avx512f|kAvx512|-mavx512f,-mfma,-Wno-maybe-uninitialized,-Wno-uninitialized"
    CACHE INTERNAL "")

# sgfpt_batch_target(<file> <prefix> <target to add the objects to> [libraries]): <file> compiled
# once per SIMD target as OBJECT library <prefix>_<name>, with SGFPT_BATCH_ARCH and
# SGFPT_BATCH_TARGET defined (and SGFPT_BATCH_ISA, the architecture's name as an identifier).
function(sgfpt_batch_target file prefix consumer)
  foreach(entry IN LISTS SGFPT_BATCH_TARGETS)
    string(REPLACE "|" ";" fields "${entry}")
    list(GET fields 0 name)
    list(GET fields 1 arch)
    list(GET fields 2 object)
    list(GET fields 3 flags)
    string(REPLACE "," ";" flags "${flags}")
    string(REGEX REPLACE "^xsimd::|<.*$" "" isa "${arch}")
    if(arch MATCHES "fma3<")
      set(isa fma3_avx2)
    endif()
    add_library(${prefix}_${name} OBJECT ${file})
    # -O2 whatever the build type (the asan preset's -Og included): the file must inline the
    # small functions of no architecture it calls (Eigen's, a configuration's copy) rather than
    # emit copies of them compiled with its instruction set (batch.no_shared_code).
    # -ffp-contract=off: GCC fuses a * b + c into an FMA where the target has one (C++'s default
    # is fast), which the scalar engine, compiled for baseline x86-64, never does; unfused, a
    # lane does the scalar arithmetic (xsimd's own functions aside).
    # EIGEN_NO_DEBUG: with its assertions (a build without NDEBUG) Eigen's constructors of a
    # double constant are too big to inline everywhere, and one came out weak and AVX2-compiled.
    target_compile_options(${prefix}_${name} PRIVATE ${flags} -O2 -ffp-contract=off)
    target_compile_definitions(${prefix}_${name} PRIVATE EIGEN_NO_DEBUG "SGFPT_BATCH_ARCH=${arch}"
                               SGFPT_BATCH_ISA=${isa} SGFPT_BATCH_TARGET=${object})
    target_link_libraries(${prefix}_${name} PRIVATE sgfpt_core sgfpt_xsimd sgfpt_warnings ${ARGN})
    target_sources(${consumer} PRIVATE $<TARGET_OBJECTS:${prefix}_${name}>)
  endforeach()
endfunction()

add_library(sgfpt_batch batch.cpp)
add_library(sgfpt::batch ALIAS sgfpt_batch)  # the name the installed package gives it
set_target_properties(sgfpt_batch PROPERTIES EXPORT_NAME batch)
target_link_libraries(sgfpt_batch PUBLIC sgfpt_core PRIVATE $<BUILD_INTERFACE:sgfpt_xsimd> $<BUILD_INTERFACE:sgfpt_warnings>)
sgfpt_batch_target(${CMAKE_CURRENT_SOURCE_DIR}/batch_target.cpp sgfpt_batch_target sgfpt_batch)
