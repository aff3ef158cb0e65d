# Experiment suites (issue 4): OpenMP threads for `sgfpt suite -j N`, and with SGFPT_MPI=ON the
# MPI scheduler (src/experiment/mpi/, outside the src/experiment/*.cpp glob, so the default
# build has no MPI dependency). Included from the end of the root CMakeLists.txt.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(sgfpt_experiment PRIVATE OpenMP::OpenMP_CXX)

option(SGFPT_MPI "Spread suites over MPI ranks (OpenMPI)" OFF)
if(SGFPT_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(sgfpt_suite_mpi ${CMAKE_CURRENT_SOURCE_DIR}/src/experiment/mpi/suite_mpi.cpp)
  target_link_libraries(sgfpt_suite_mpi PUBLIC sgfpt_experiment MPI::MPI_CXX PRIVATE OpenMP::OpenMP_CXX sgfpt_warnings)
  target_link_libraries(sgfpt PRIVATE sgfpt_suite_mpi)
  target_compile_definitions(sgfpt PRIVATE SGFPT_WITH_MPI)
  if(TARGET test_suite_mpi)
    target_compile_definitions(test_suite_mpi PRIVATE SGFPT_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()
