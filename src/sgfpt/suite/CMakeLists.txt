# Experiment suites (namespace sgfpt::suite, issue 4): lists, grids, Monte Carlo, run on OpenMP
# threads for `sgfpt suite -j N`; with SGFPT_MPI=ON also the MPI scheduler of mpi/ (target
# sgfpt_suite_mpi, outside this folder's *.cpp glob, so the default build has no MPI dependency).
find_package(OpenMP REQUIRED COMPONENTS CXX)

file(GLOB SGFPT_SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_suite ${SGFPT_SUITE_SOURCES})
add_library(sgfpt::suite ALIAS sgfpt_suite)  # the name the installed package gives it
set_target_properties(sgfpt_suite PROPERTIES EXPORT_NAME suite)
target_link_libraries(sgfpt_suite PUBLIC sgfpt_io sgfpt_batch nlohmann_json::nlohmann_json
                                  PRIVATE $<IF:${SGFPT_STATIC},${SGFPT_GOMP_ARCHIVE},OpenMP::OpenMP_CXX>
                                          ${SGFPT_FMT} $<BUILD_INTERFACE:sgfpt_warnings>
                                          $<BUILD_INTERFACE:Boost::headers>)

if(SGFPT_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(sgfpt_suite_mpi mpi/suite_mpi.cpp)
  add_library(sgfpt::suite_mpi ALIAS sgfpt_suite_mpi)
  set_target_properties(sgfpt_suite_mpi PROPERTIES EXPORT_NAME suite_mpi)
  target_link_libraries(sgfpt_suite_mpi PUBLIC sgfpt_suite MPI::MPI_CXX
                                        PRIVATE OpenMP::OpenMP_CXX fmt::fmt $<BUILD_INTERFACE:sgfpt_warnings>)
endif()
