# The Python module `sensornoise` (docs/python.md): the compiled half
# `_sensornoise` over sensornoise::workbench, and the package around it in
# python/sensornoise. Built whenever pybind11 (Debian pybind11-dev) is found;
# the package is laid out in <build>/python, where PYTHONPATH can point, and
# `cmake --install` puts it where the interpreter looks (SN_PYTHON_INSTALL_DIR).
if(SN_SANITIZE OR SN_FUZZ)
  # An instrumented extension needs the sanitizer runtime preloaded into the
  # interpreter; the sanitizer builds test the libraries through the C++ tests.
  return()
endif()
# Debian's interpreter by default: its numpy comes with the set-up's packages
# (another python3 on PATH, e.g. pyenv's, may have none). -DPython3_EXECUTABLE chooses.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(STATUS "sensornoise: pybind11 or the Python headers not found; the Python module is not built")
  return()
endif()
message(STATUS "sensornoise: Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
set(SN_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for (tests/python)")

pybind11_add_module(sn_python MODULE NO_EXTRAS
  bindings/module.cc
  bindings/python_errors.cc
  bindings/python_values.cc
  bindings/python_settings.cc
  bindings/analysis_bindings.cc
  bindings/recording_bindings.cc
  bindings/model_bindings.cc
  bindings/fit_bindings.cc
  bindings/validation_bindings.cc
  bindings/export_bindings.cc
  bindings/simulation_bindings.cc
  bindings/run_bindings.cc
)
set(SN_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/sensornoise)
set_target_properties(sn_python PROPERTIES OUTPUT_NAME _sensornoise
  LIBRARY_OUTPUT_DIRECTORY ${SN_PYTHON_PACKAGE_DIR})
target_link_libraries(sn_python PRIVATE sensornoise::workbench sn_warnings)

set(SN_PYTHON_SOURCES __init__.py __init__.pyi py.typed _errors.py _curves.py _model.py _fit.py _validation.py
  _recording.py)
foreach(file ${SN_PYTHON_SOURCES})
  configure_file(sensornoise/${file} ${SN_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

set(SN_PYTHON_INSTALL_DIR "" CACHE PATH "where `cmake --install` puts the sensornoise package (default: the interpreter's site folder)")
set(sn_python_site ${SN_PYTHON_INSTALL_DIR})
if(NOT sn_python_site)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
    OUTPUT_VARIABLE sn_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
set(SN_PYTHON_SITE ${sn_python_site} CACHE INTERNAL "the folder `cmake --install` puts the package in")
install(TARGETS sn_python LIBRARY DESTINATION ${sn_python_site}/sensornoise COMPONENT python)
list(TRANSFORM SN_PYTHON_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/sensornoise/)
install(FILES ${SN_PYTHON_SOURCES} DESTINATION ${sn_python_site}/sensornoise COMPONENT python)
