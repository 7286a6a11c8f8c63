# The Python module tsm_tune (README, "Python API"): importable from the
# build tree with PYTHONPATH=build/python, installed with cmake --install.
# Target tsm_python (tsm_tune is the tuner library); the module file is tsm_tune.
pybind11_add_module(tsm_python MODULE NO_EXTRAS  # no LTO: it only slows the link
  src/module.cc
  src/errors.cc
  src/json_object.cc
  src/interruptible.cc
  src/spec_bindings.cc
  src/analyze_bindings.cc
  src/simulate_bindings.cc
  src/tune_bindings.cc
  src/robust_bindings.cc
  src/falsify_bindings.cc
  src/rates_bindings.cc
  src/pareto_bindings.cc
  src/identify_bindings.cc
)
target_link_libraries(tsm_python PRIVATE tsm::app)
set_target_properties(tsm_python PROPERTIES UNITY_BUILD ${TSM_UNITY_BUILD})
if(TSM_PCH)  # pybind11 and JSON are most of each binding's compile time
  target_precompile_headers(tsm_python PRIVATE <pybind11/pybind11.h> <pybind11/numpy.h>
                            <pybind11/stl.h> <nlohmann/json.hpp> <Eigen/Dense>)
endif()
set_target_properties(tsm_python PROPERTIES OUTPUT_NAME tsm_tune
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

set(TSM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the module (relative to the prefix)")
install(TARGETS tsm_python LIBRARY DESTINATION ${TSM_PYTHON_INSTALL_DIR})
# The type stubs beside the module, in the build tree and where it installs; installed
# also as a PEP 561 stub package with its py.typed marker (mypy reads a module's stubs
# from there), as pip install . does (python/setup.py, docs/python_install.md).
configure_file(tsm_tune.pyi ${CMAKE_BINARY_DIR}/python/tsm_tune.pyi COPYONLY)
install(FILES tsm_tune.pyi DESTINATION ${TSM_PYTHON_INSTALL_DIR})
install(FILES tsm_tune.pyi DESTINATION ${TSM_PYTHON_INSTALL_DIR}/tsm_tune-stubs RENAME __init__.pyi)
install(FILES packaging/py.typed DESTINATION ${TSM_PYTHON_INSTALL_DIR}/tsm_tune-stubs)

if(BUILD_TESTING)
  set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "TSM_TUNE_CLI=$<TARGET_FILE:tsm-tune>"
          "TSM_BUILD_DIR=${CMAKE_BINARY_DIR}"
          "MPLBACKEND=Agg")
  if(TSM_SANITIZERS OR TSM_FUZZ)
    # The interpreter is not instrumented: the sanitizers' runtime is loaded
    # first, and the interpreter's own allocations at exit are not leaks of ours.
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      set(runtime libclang_rt.asan-x86_64.so)
    else()
      set(runtime libasan.so)
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
                    OUTPUT_VARIABLE runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND env "LD_PRELOAD=${runtime}" "ASAN_OPTIONS=detect_leaks=0")
  endif()
  # The pytest suite in three parts that CTest runs side by side (the
  # studies and the searches are each most of its time).
  set(py_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set(py_studies ${py_tests}/test_robust.py)
  set(py_searches ${py_tests}/test_tune.py ${py_tests}/test_falsify.py ${py_tests}/test_pareto.py)
  file(GLOB py_rest ${py_tests}/test_*.py)
  list(REMOVE_ITEM py_rest ${py_studies} ${py_searches})
  add_test(NAME python_api COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${py_rest})
  add_test(NAME python_api_studies
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${py_studies})
  add_test(NAME python_api_searches
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${py_searches})
  add_test(NAME python_example_fig4
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/fig4.py
                   -o ${CMAKE_BINARY_DIR}/python/fig4.png)
  set_tests_properties(python_api python_api_studies python_api_searches python_example_fig4
                       PROPERTIES ENVIRONMENT "${env}" WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # seconds: started first (tests/CMakeLists.txt)
  set_tests_properties(python_api python_api_studies python_api_searches PROPERTIES COST 28)
  # pip install . (pyproject.toml) into a fresh venv, offline, reusing this tree's module.
  add_test(NAME python_pip_install
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/pip_install_check.py
                   --source ${PROJECT_SOURCE_DIR} --build ${CMAKE_BINARY_DIR})
  set_tests_properties(python_pip_install PROPERTIES ENVIRONMENT "${env}" LABELS "python;pip"
                       TIMEOUT 300 COST 20)
endif()
