find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per unit; each is registered test by test with ctest.
function(sgfpt_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE sgfpt_experiment GTest::gtest GTest::gtest_main sgfpt_warnings)
  target_compile_definitions(${name} PRIVATE
    SGFPT_EXE="$<TARGET_FILE:sgfpt>"
    SGFPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} sgfpt)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB SGFPT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS SGFPT_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  sgfpt_test(${name} ${src})
endforeach()

add_subdirectory(sundials)

# GCC 12 at -O1 and above (asan preset) inlines the replaced operator new/delete of this test
# and then warns falsely that free() releases memory from operator new (both are the test's own
# malloc/free pair).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(test_allocations.cpp PROPERTIES COMPILE_OPTIONS -Wno-mismatched-new-delete)
endif()
add_subdirectory(extension)
