# Tests of the SUNDIALS integrators; golden values come from SUNDIALS' own published example
# outputs (Debian libsundials-dev), read at test time.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SGFPT_SUNDIALS_EXAMPLES_DIR "/usr/share/doc/libsundials-dev/examples" CACHE PATH
    "SUNDIALS examples with their published outputs (cvode/serial/*.out)")

foreach(name test_cvode_examples test_cvode_disc test_sundials_accuracy test_sundials_failures
             test_arkode_tables)
  set(target sundials_${name})
  add_executable(${target} ${name}.cpp)
  target_link_libraries(${target} PRIVATE sgfpt_sundials GTest::gtest GTest::gtest_main
                                          sgfpt_warnings sgfpt_test_options)
  target_compile_definitions(${target} PRIVATE
    SGFPT_SUNDIALS_EXAMPLES_DIR="${SGFPT_SUNDIALS_EXAMPLES_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
