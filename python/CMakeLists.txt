# The Python package sgfpt (docs/python.md): the extension module sgfpt._sgfpt (pybind11) and
# the pure-Python files beside it, assembled in ${PROJECT_BINARY_DIR}/python/sgfpt so that
# PYTHONPATH=build/release/python imports it from the build tree.
set(SGFPT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/sgfpt)
# NO_EXTRAS: no link-time optimisation (the core is in static libraries compiled without it; LTO
# only lengthens the link) and no stripping.
pybind11_add_module(sgfpt_python MODULE NO_EXTRAS
  src/module.cpp src/py_run.cpp src/py_suite.cpp src/py_sigmoid.cpp src/py_tune.cpp)
# One translation unit: pybind11's templates are most of the compile time, paid once.
set_target_properties(sgfpt_python PROPERTIES
  OUTPUT_NAME _sgfpt
  LIBRARY_OUTPUT_DIRECTORY ${SGFPT_PYTHON_DIR}
  UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(sgfpt_python PRIVATE sgfpt_tune sgfpt_plot sgfpt_accuracy sgfpt_suite sgfpt_io
                                           sgfpt_fuzzy_io fmt::fmt sgfpt_warnings)

file(GLOB SGFPT_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sgfpt/*.py)
set(copied "")
foreach(f IN LISTS SGFPT_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SGFPT_PYTHON_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SGFPT_PYTHON_DIR}/${name}
    DEPENDS ${f} VERBATIM)
  list(APPEND copied ${SGFPT_PYTHON_DIR}/${name})
endforeach()
add_custom_target(sgfpt_python_files ALL DEPENDS ${copied})
add_dependencies(sgfpt_python sgfpt_python_files)

# <prefix>/lib/python3/dist-packages/sgfpt: Debian's layout, on sys.path only for prefix /usr
# (elsewhere PYTHONPATH=<prefix>/lib/python3/dist-packages; docs/python.md).
set(SGFPT_PYTHON_INSTALL_DIR lib/python3/dist-packages/sgfpt CACHE STRING
    "Where cmake --install puts the Python package, below the prefix")
install(TARGETS sgfpt_python LIBRARY DESTINATION ${SGFPT_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES ${SGFPT_PYTHON_FILES} DESTINATION ${SGFPT_PYTHON_INSTALL_DIR} COMPONENT python)
