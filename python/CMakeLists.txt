# The Python package `parkstack`: the compiled module `_parkstack` (pybind11)
# and its Python wrapper. In the build tree it is importable from
# <build>/python (the tests set PYTHONPATH there); `cmake --install` puts it in
# PARKSTACK_PYTHON_INSTALL_DIR, finding the libraries by a relative RPATH.
set(PARKSTACK_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH
    "Where the Python package is installed, relative to the prefix (Debian's dist-packages)")
set(package_dir ${PROJECT_BINARY_DIR}/python/parkstack)

pybind11_add_module(parkstack_python src/module.cpp)
target_link_libraries(parkstack_python PRIVATE parkstack::stack parkstack::runner parkstack::report)
parkstack_warnings(parkstack_python)
file(RELATIVE_PATH to_libdir /prefix/${PARKSTACK_PYTHON_INSTALL_DIR}/parkstack /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(parkstack_python PROPERTIES OUTPUT_NAME _parkstack LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                                                  INSTALL_RPATH "$ORIGIN/${to_libdir}")
add_custom_command(OUTPUT ${package_dir}/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/parkstack/__init__.py ${package_dir}/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parkstack/__init__.py)
add_custom_target(parkstack_python_package ALL DEPENDS ${package_dir}/__init__.py)
add_dependencies(parkstack_python parkstack_python_package)

install(TARGETS parkstack_python LIBRARY DESTINATION ${PARKSTACK_PYTHON_INSTALL_DIR}/parkstack)
install(FILES parkstack/__init__.py DESTINATION ${PARKSTACK_PYTHON_INSTALL_DIR}/parkstack)
