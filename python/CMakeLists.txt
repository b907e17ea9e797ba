# python/: the `swarmbench` Python module (pybind11), built when Python's headers and
# pybind11 are present (Debian: python3-dev, pybind11-dev). Importable from the build
# tree with PYTHONPATH=<build>/python; installed beside the CLI by `cmake --install`.
# Debian's python3 (whose python3-numpy users have) unless one is chosen with
# -DPython3_EXECUTABLE=...; a python3 earlier on PATH (pyenv, a venv) is not taken by chance.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "swarmbench: no Python module (needs python3-dev and pybind11-dev)")
  return()
endif()
pybind11_add_module(swarmbench_python MODULE NO_EXTRAS swarmbench_module.cpp)  # no LTO: a quicker build
set_target_properties(swarmbench_python PROPERTIES OUTPUT_NAME swarmbench LIBRARY_OUTPUT_DIRECTORY
                      ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(swarmbench_python PRIVATE swarmbench_experiments swarmbench_options)
set(SWARMBENCH_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python module, under the prefix")
set_target_properties(swarmbench_python PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS swarmbench_python LIBRARY DESTINATION ${SWARMBENCH_PYTHON_DIR})
set(SWARMBENCH_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(SWARMBENCH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
