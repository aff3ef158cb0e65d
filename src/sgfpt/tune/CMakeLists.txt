# Tuning (namespace sgfpt::tune, docs/tuning.md): a law's parameters chosen by NLopt's
# optimizers (or a grid) over a suite's runs. NLopt's C library is shared in every build (Debian
# ships no archive; it needs libm only), its C++ header wraps it.
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(NLopt 2.7 REQUIRED)

file(GLOB SGFPT_TUNE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_tune ${SGFPT_TUNE_SOURCES})
add_library(sgfpt::tune ALIAS sgfpt_tune)
set_target_properties(sgfpt_tune PROPERTIES EXPORT_NAME tune)
target_link_libraries(sgfpt_tune PUBLIC sgfpt_suite sgfpt_io nlohmann_json::nlohmann_json
                                 PRIVATE NLopt::nlopt $<IF:${SGFPT_STATIC},${SGFPT_GOMP_ARCHIVE},OpenMP::OpenMP_CXX>
                                         ${SGFPT_FMT} $<BUILD_INTERFACE:sgfpt_warnings>)
