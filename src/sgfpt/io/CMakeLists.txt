# Descriptor I/O (namespace sgfpt::io): descriptors -> Config and back (the only JSON code of the
# libraries below the studies), bounded input files, the files a model names, output directories
# and their markers, the run writers, the work limit, interrupts. Every .cpp of this folder.
file(GLOB SGFPT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_io ${SGFPT_IO_SOURCES})
add_library(sgfpt::io ALIAS sgfpt_io)  # the name the installed package gives it
set_target_properties(sgfpt_io PROPERTIES EXPORT_NAME io)
target_link_libraries(sgfpt_io PUBLIC sgfpt_fuzzy_io sgfpt_core nlohmann_json::nlohmann_json
                               PRIVATE ${SGFPT_FMT} $<BUILD_INTERFACE:dragonbox::dragonbox>
                                       $<BUILD_INTERFACE:sgfpt_warnings>)
# The version goes into output markers and --version.
set_source_files_properties(output_marker.cpp PROPERTIES COMPILE_DEFINITIONS SGFPT_VERSION="${PROJECT_VERSION}")

# provenance.cpp's build facts (cmake/BuildInfo.cmake): the git revision is the build's HEAD, so
# the file is generated on every build, not at configure time; rewritten only when it changes.
find_package(Git QUIET)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(build_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
if(SGFPT_NATIVE)
  string(APPEND build_flags " -march=native")
endif()
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/provenance_build.cpp)
add_custom_target(sgfpt_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info_cpp}
          "-DGIT=${GIT_EXECUTABLE}" "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}" "-DCXX_FLAGS=${build_flags}"
          "-DCOMPILER_ID=${CMAKE_CXX_COMPILER_ID}" "-DCOMPILER_VERSION=${CMAKE_CXX_COMPILER_VERSION}"
          -DWITH_MPI=${SGFPT_MPI} -P ${PROJECT_SOURCE_DIR}/cmake/BuildInfo.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "Recording the build's git revision"
  VERBATIM)
target_sources(sgfpt_io PRIVATE ${build_info_cpp})
add_dependencies(sgfpt_io sgfpt_build_info)
