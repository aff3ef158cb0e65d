# Extension points (docs/extending.md): each ext_*.cpp adds one kind (a plant, a law, a sigmoid,
# a membership, an integrator) in one file with one registration line. `sgfpt_extended` is the
# sgfpt command with them linked in: the CLI's own objects plus those files, nothing else edited. test_extension runs it end to end.
file(GLOB SGFPT_EXTENSION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ext_*.cpp)
add_executable(sgfpt_extended ${SGFPT_EXTENSION_SOURCES})
target_link_libraries(sgfpt_extended PRIVATE sgfpt_cli sgfpt_warnings)

add_executable(test_extension test_extension.cpp)
target_link_libraries(test_extension PRIVATE sgfpt_plot sgfpt_accuracy sgfpt_suite sgfpt_io sgfpt_fuzzy_io fmt::fmt GTest::gtest GTest::gtest_main sgfpt_warnings sgfpt_test_options)
target_include_directories(test_extension PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_extension PRIVATE
  SGFPT_EXE="$<TARGET_FILE:sgfpt_extended>"
  SGFPT_PLAIN_EXE="$<TARGET_FILE:sgfpt>"
  SGFPT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_extension sgfpt_extended sgfpt)
gtest_discover_tests(test_extension DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
