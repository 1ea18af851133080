# The Python package's tests (pytest, Debian's python3-pytest), one CTest entry per file,
# label `python`. They import the package from <build>/python and run the tools in <build>/bin.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                RESULT_VARIABLE _ft_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(_ft_no_pytest)
  message(STATUS "futuretracks: python3-pytest not found: the python tests are not registered")
  return()
endif()
set(_ft_py_tests score dataset generate predictions checkpoint torch examples pip_install)
foreach(_t ${_ft_py_tests})
  add_test(NAME python_${_t}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${_t}.py)
  set_tests_properties(python_${_t} PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FT_BIN_DIR=${CMAKE_BINARY_DIR}/bin;FT_BUILD_DIR=${CMAKE_BINARY_DIR};FT_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
endforeach()
