# pytest of the Python module (tests/python/README.md): one ctest test per file,
# label "python"; each compares the module with the sensornoise executable.
if(NOT TARGET sn_python)
  return()
endif()
set(SN_PYTEST_FILES test_cli_agreement test_numpy_reference test_errors test_arrays test_memory_and_threads
  test_quickstart test_stub test_interrupt)
foreach(file IN LISTS SN_PYTEST_FILES)
  add_test(NAME Python.${file}
           COMMAND ${SN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs
                   ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py)
  set_tests_properties(Python.${file} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SENSORNOISE_CLI=$<TARGET_FILE:sensornoise>;PYTHONDONTWRITEBYTECODE=1"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The notebook a new user runs first, executed as they would (jupyter nbconvert):
# it cannot rot. Its HTML is kept in the build folder for the browser check.
find_program(SN_JUPYTER jupyter)
if(SN_JUPYTER)
  add_test(NAME Python.quickstart_notebook
           COMMAND ${SN_JUPYTER} nbconvert --to html --execute --ExecutePreprocessor.timeout=600
                   --ExecutePreprocessor.kernel_name=python3 --output-dir ${CMAKE_BINARY_DIR}/examples
                   ${PROJECT_SOURCE_DIR}/examples/quickstart.ipynb)
  set_tests_properties(Python.quickstart_notebook PROPERTIES LABELS python TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR} FIXTURES_SETUP quickstart_html)
  add_test(NAME Python.quickstart_notebook_in_browser
           COMMAND ${SN_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/notebook_in_browser.py
                   ${CMAKE_BINARY_DIR}/examples/quickstart.html ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(Python.quickstart_notebook_in_browser PROPERTIES LABELS python TIMEOUT 300
    SKIP_RETURN_CODE 77 FIXTURES_REQUIRED quickstart_html)
else()
  message(STATUS "jupyter (Debian jupyter-nbconvert) not found: the notebook test is not registered")
endif()
