# The core (namespace sgfpt): mathematics only (no JSON, files, threads). Its sources are every
# .cpp under src/sgfpt/ except those of the layers' folders, each of which is a library of its
# own (its CMakeLists.txt), depending only on the ones before it in SGFPT_LAYERS.
set(SGFPT_LAYERS fuzzy_io io suite accuracy plot)

file(GLOB_RECURSE SGFPT_CORE_SOURCES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(JOIN SGFPT_LAYERS "|" layers)
list(FILTER SGFPT_CORE_SOURCES EXCLUDE REGEX "^(${layers})/")
add_library(sgfpt_core ${SGFPT_CORE_SOURCES})
# src/: #include <sgfpt/...>.
target_include_directories(sgfpt_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sgfpt_core PUBLIC Eigen3::Eigen sgfpt_sundials PRIVATE sgfpt_warnings)

foreach(layer IN LISTS SGFPT_LAYERS)
  add_subdirectory(${layer})
endforeach()
