# Experiment suites (namespace sgfpt::suite, issue 4): lists, grids, Monte Carlo, run on OpenMP
# threads for `sgfpt suite -j N`; with SGFPT_MPI=ON also the MPI scheduler of mpi/ (target
# sgfpt_suite_mpi, outside this folder's *.cpp glob, so the default build has no MPI dependency).
find_package(OpenMP REQUIRED COMPONENTS CXX)

file(GLOB SGFPT_SUITE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgfpt_suite ${SGFPT_SUITE_SOURCES})
target_link_libraries(sgfpt_suite PUBLIC sgfpt_io nlohmann_json::nlohmann_json
                                  PRIVATE OpenMP::OpenMP_CXX fmt::fmt sgfpt_warnings)

if(SGFPT_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(sgfpt_suite_mpi mpi/suite_mpi.cpp)
  target_link_libraries(sgfpt_suite_mpi PUBLIC sgfpt_suite MPI::MPI_CXX
                                        PRIVATE OpenMP::OpenMP_CXX fmt::fmt sgfpt_warnings)
endif()
