# SUNDIALS integrators (CVODE, ARKODE ERKStep) over a generic ODE-system interface (SPEC 8).
# The fixed-step integrators (euler, semi-implicit euler, rk4) are header-only and need no target.
find_package(SUNDIALS 6 REQUIRED)

add_library(sgfpt_sundials STATIC
  sundials_support.cpp
  cvode.cpp
  arkode.cpp
  erk_tables.cpp
)
# Project root, so that #include "integrators/cvode.hpp" works.
target_include_directories(sgfpt_sundials PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(sgfpt_sundials PUBLIC cxx_std_20)
# PUBLIC: integrators/sundials_support.hpp includes SUNDIALS headers (cvode.hpp/arkode.hpp don't).
target_link_libraries(sgfpt_sundials
  PUBLIC
    SUNDIALS::cvode_shared
    SUNDIALS::arkode_shared
    SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared
    SUNDIALS::sunnonlinsolfixedpoint_shared
  PRIVATE
    sgfpt_warnings
)
