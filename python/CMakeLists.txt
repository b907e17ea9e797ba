# python/: the `swarmbench` Python package (pybind11), built when Python's headers and
# pybind11 are present (Debian: python3-dev, pybind11-dev). Importable from the build
# tree with PYTHONPATH=<build>/python; installed beside the CLI by `cmake --install`.
# Debian's python3 (whose python3-numpy users have) unless one is chosen with
# -DPython3_EXECUTABLE=...; a python3 earlier on PATH (pyenv, a venv) is not taken by chance.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.11 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "swarmbench: no Python module (needs python3-dev and pybind11-dev)")
  return()
endif()
# The package: pure Python (python/swarmbench/) over the extension swarmbench._core, laid
# out in <build>/python/swarmbench/ exactly as it is installed.
set(swarmbench_package_dir ${CMAKE_CURRENT_BINARY_DIR}/swarmbench)
pybind11_add_module(swarmbench_python MODULE NO_EXTRAS module.cpp episode_bindings.cpp optimizer_bindings.cpp
                    results_bindings.cpp)  # no LTO: a quicker build
set_target_properties(swarmbench_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${swarmbench_package_dir})
target_link_libraries(swarmbench_python PRIVATE swarmbench_cli swarmbench_toml swarmbench_options)
set(swarmbench_python_sources __init__.py __main__.py _algorithms.py _results.py)
foreach(f ${swarmbench_python_sources})
  configure_file(swarmbench/${f} ${swarmbench_package_dir}/${f} COPYONLY)
  list(APPEND swarmbench_python_files ${CMAKE_CURRENT_SOURCE_DIR}/swarmbench/${f})
endforeach()
set(SWARMBENCH_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python package, under the prefix")
set_target_properties(swarmbench_python PROPERTIES INSTALL_RPATH "$ORIGIN/../../..")  # <prefix>/lib
install(TARGETS swarmbench_python LIBRARY DESTINATION ${SWARMBENCH_PYTHON_DIR}/swarmbench)
install(FILES ${swarmbench_python_files} DESTINATION ${SWARMBENCH_PYTHON_DIR}/swarmbench)
set(SWARMBENCH_PYTHON_MODULE_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
set(SWARMBENCH_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
