# The Python package `usvsim` (python/README.md): the pybind11 core `_usvsim` and the
# pure-Python parts (python/usvsim/*.py), laid out in ${PROJECT_BINARY_DIR}/python/usvsim so
# that `PYTHONPATH=build/python /usr/bin/python3 -c "import usvsim"` works from the build tree.
pybind11_add_module(_usvsim MODULE src/module.cpp)
target_link_libraries(_usvsim PRIVATE usvsim_engine usvsim_project)
set_target_properties(_usvsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/usvsim)
# pybind11_add_module adds -fvisibility=hidden; the static engine is compiled without it,
# which is fine for a module that exports only its init function.

file(GLOB _usvsim_py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/usvsim/*.py)
set(_usvsim_py_out)
foreach(_f ${_usvsim_py})
  get_filename_component(_n ${_f} NAME)
  set(_o ${PROJECT_BINARY_DIR}/python/usvsim/${_n})
  add_custom_command(OUTPUT ${_o} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_f} ${_o}
                     DEPENDS ${_f} COMMENT "python/usvsim/${_n}" VERBATIM)
  list(APPEND _usvsim_py_out ${_o})
endforeach()
add_custom_target(usvsim_python ALL DEPENDS ${_usvsim_py_out})
add_dependencies(_usvsim usvsim_python)
# A Python run looks for plugins in build/lib (the package adds it to USVSIM_PLUGIN_PATH).
add_dependencies(_usvsim usvsim_controllers)

install(TARGETS _usvsim LIBRARY DESTINATION ${USVSIM_PYTHON_INSTALL_DIR}/usvsim)
install(FILES ${_usvsim_py} DESTINATION ${USVSIM_PYTHON_INSTALL_DIR}/usvsim)
