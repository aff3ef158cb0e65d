# The API reference: `cmake --build --preset release --target docs` (scripts/docs.sh) writes
# ${PROJECT_BINARY_DIR}/docs/html with doxygen, and fails on any doxygen warning. Doxygen is
# optional: without it the target only says how to install it, and nothing else needs it.
find_package(Doxygen QUIET)

# Every installed header (cmake/sgfptPackage.cmake: src/sgfpt/**.hpp, integrators/*.hpp but the
# *_internal.hpp, which are not installed) is in the reference by default, globbed, so a header
# added to those folders is too, and every declaration in it must be documented (the build fails
# otherwise). src/sgfpt/suite/mpi/suite_mpi.hpp is in it although it is installed only with
# -DSGFPT_MPI=ON: doxygen only reads it, so a configuration without MPI is unaffected, and the
# reference stays the same whichever way the build was configured.
file(GLOB_RECURSE SGFPT_DOC_HEADERS CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/src/sgfpt/*.hpp ${PROJECT_SOURCE_DIR}/integrators/*.hpp)
list(FILTER SGFPT_DOC_HEADERS EXCLUDE REGEX "_internal\\.hpp$")
# Installed headers to leave out of the reference (paths from the top of the project): none.
# Every installed header is one a user may include, simulation_impl.hpp too (register_plant<P>,
# docs/extending.md). A header listed here would have to say why; the *_internal.hpp above are
# not installed.
set(SGFPT_DOC_HEADER_EXCLUDES)
if(SGFPT_DOC_HEADER_EXCLUDES)
  list(REMOVE_ITEM SGFPT_DOC_HEADERS ${SGFPT_DOC_HEADER_EXCLUDES})
endif()
# The pages beside docs/api.md (the main page): each must build without a warning too. Not
# model.md, descriptor.md, cli.md, suites.md, accuracy.md: doxygen 1.9.4 resolves neither their
# GitHub heading anchors (descriptor.md#plants, cli.md#limits-on-inputs-and-work) nor model.md's
# link to ../README.md, and the pages stay GitHub Markdown (descriptor.md is `sgfpt schema`'s
# output); suites.md and accuracy.md link into descriptor.md.
set(SGFPT_DOC_PAGES extending.md install.md batch.md)

set(inputs ${PROJECT_SOURCE_DIR}/docs/api.md)
foreach(page IN LISTS SGFPT_DOC_PAGES)
  list(APPEND inputs ${PROJECT_SOURCE_DIR}/docs/${page})
endforeach()
# integrators/ through the link ${PROJECT_BINARY_DIR}/include/sgfpt/integrators (made by
# integrators/CMakeLists.txt), so that the reference names them as they are included.
foreach(header IN LISTS SGFPT_DOC_HEADERS)
  if(header MATCHES "^integrators/")
    list(APPEND inputs ${PROJECT_BINARY_DIR}/include/sgfpt/${header})
  else()
    list(APPEND inputs ${PROJECT_SOURCE_DIR}/${header})
  endif()
endforeach()
list(JOIN inputs " \\\n                         " SGFPT_DOXYGEN_INPUT)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

if(DOXYGEN_FOUND)
  # doxygen exits non-zero on a warning (WARN_AS_ERROR = FAIL_ON_WARNINGS), after reporting all.
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/html
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "API reference: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
    VERBATIM)
else()
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E echo
            "doxygen not found: install it (Debian: apt-get install doxygen, or scripts/install-deps.sh), then configure again"
    COMMAND ${CMAKE_COMMAND} -E false
    VERBATIM)
endif()
