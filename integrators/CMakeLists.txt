# SUNDIALS integrators (CVODE, ARKODE ERKStep) over a generic ODE-system interface (docs/model.md §8).
# The fixed-step integrators (euler, semi-implicit euler, rk4) are header-only and need no target.
# The SUNDIALS plumbing (sundials_support.hpp, erk_tables_internal.hpp) is in namespace
# sgfpt::integrators::detail, apart from SUNDIALS' own `sundials::`.
find_package(SUNDIALS 6 REQUIRED)

add_library(sgfpt_sundials STATIC
  sundials_support.cpp
  sundials_integrator.cpp
  cvode.cpp
  arkode.cpp
  erk_tables.cpp
)
add_library(sgfpt::sundials ALIAS sgfpt_sundials)  # the name the installed package gives it
set_target_properties(sgfpt_sundials PROPERTIES EXPORT_NAME sundials)
# This folder stays the project's top-level integrators/ and is included as
# <sgfpt/integrators/cvode.hpp>: ${PROJECT_BINARY_DIR}/include/sgfpt/integrators is a symbolic
# link to it, and ${PROJECT_BINARY_DIR}/include the include directory. Installed, the headers are
# copied to <prefix>/include/sgfpt/integrators/ (the top-level CMakeLists.txt), the same path.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/include/sgfpt)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/include/sgfpt/integrators SYMBOLIC)
target_include_directories(sgfpt_sundials PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sgfpt_sundials PUBLIC cxx_std_20)
# PUBLIC: sundials_support.hpp includes SUNDIALS headers (cvode.hpp/arkode.hpp don't).
# The static command takes Debian's archives, when there are (the top-level CMakeLists.txt
# reads SGFPT_STATIC_MISSING). SUNDIALS::sunlinsoldense_static itself names
# sunmatrixdense_shared: the archive comes first on the line, so --as-needed drops the shared one,
# and tests/test_startup.cpp fails if a shared library ever stays.
if(SGFPT_STATIC_COMMAND)
  foreach(component cvode arkode nvecserial sunmatrixdense sunlinsoldense sunnonlinsolfixedpoint)
    if(NOT TARGET SUNDIALS::${component}_static)
      set_property(GLOBAL APPEND PROPERTY SGFPT_STATIC_MISSING SUNDIALS::${component}_static)
    endif()
  endforeach()
endif()
target_link_libraries(sgfpt_sundials
  PUBLIC
    $<IF:${SGFPT_STATIC},SUNDIALS::cvode_static,SUNDIALS::cvode_shared>
    $<IF:${SGFPT_STATIC},SUNDIALS::arkode_static,SUNDIALS::arkode_shared>
    $<IF:${SGFPT_STATIC},SUNDIALS::nvecserial_static,SUNDIALS::nvecserial_shared>
    $<IF:${SGFPT_STATIC},SUNDIALS::sunmatrixdense_static,SUNDIALS::sunmatrixdense_shared>
    $<IF:${SGFPT_STATIC},SUNDIALS::sunlinsoldense_static,SUNDIALS::sunlinsoldense_shared>
    $<IF:${SGFPT_STATIC},SUNDIALS::sunnonlinsolfixedpoint_static,SUNDIALS::sunnonlinsolfixedpoint_shared>
  PRIVATE
    $<BUILD_INTERFACE:sgfpt_warnings>
)
