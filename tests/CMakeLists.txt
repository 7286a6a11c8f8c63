# One GoogleTest executable per test file, one CTest registration each.
# Every test links the modules' static libraries (no source is compiled
# twice) and is compiled at -O1 with one shared precompiled header: a test's
# own code is assertions around the optimised libraries, and GoogleTest, JSON
# and Eigen are most of its compile time.
include(GoogleTest)
set(tsm_test_options $<$<CONFIG:Release>:-O1>)
if(TSM_SANITIZERS OR TSM_FUZZ)
  # Sanitized, the tests' own code compiles twice as fast at -O0, and the
  # work they test runs in the libraries (-O1, -O2), not in it.
  set(tsm_test_options -O0)
endif()
if(TSM_PCH)
  add_executable(tsm_test_pch support/pch_main.cc)
  target_link_libraries(tsm_test_pch PRIVATE tsm::app GTest::gtest)
  target_include_directories(tsm_test_pch PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(tsm_test_pch PRIVATE ${tsm_test_options})
  target_precompile_headers(tsm_test_pch PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>
                            <filesystem> <functional> <map> <memory> <optional> <string> <vector>)
endif()
# The slowest tests' seconds (Release, 2 cores): CTest starts the costliest
# first, so that a fresh build, which has no timing history yet, does not end
# waiting on one of them.
set(tsm_test_costs tune_tuner_test=10 cli_tune_test=6 cli_urdf_spec_test=8 cli_pareto_test=7
    report_paper_report_test=7 sim_simulator_observed_acceleration_test=8)
function(tsm_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(${name} PRIVATE ${tsm_test_options})
  if(TSM_PCH AND ARGN)  # a test that links no module lacks their include paths and definitions
    target_precompile_headers(${name} REUSE_FROM tsm_test_pch)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  foreach(cost IN LISTS tsm_test_costs)
    if(cost MATCHES "^${name}=(.*)$")
      set_tests_properties(${name} PROPERTIES COST ${CMAKE_MATCH_1})
    endif()
  endforeach()
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

# tsm_test_optimised(TARGET...): tests whose own code does the numerics (a
# reference integrator, generated logs, random systems) compile at -O2, without
# the shared precompiled header (built at the tests' level): sanitized at -O0
# they run ten to a hundred times slower than in Release.
function(tsm_test_optimised)
  foreach(target IN LISTS ARGN)
    set_target_properties(${target} PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)
    target_compile_options(${target} PRIVATE -O2)
  endforeach()
endfunction()

set(tsm_test_modules common model reference control design sim tune robust identify spec io study report
    cli fuzz scaleout slurm repro)
foreach(module IN LISTS tsm_test_modules)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The include graph of src/tsm follows the layers (README.md, "Layout").
tsm_add_test(layering_test layering_test.cc)

# The manual's command lines name commands, options and files the tool has; the spec fields
# it names (its spec-field tables and ```json blocks) are the ones the parser knows, both ways;
# its relative links resolve.
if(EXISTS /usr/bin/python3)
  add_test(NAME docs_commands_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_commands_test.py
                   $<TARGET_FILE:tsm-tune> ${PROJECT_SOURCE_DIR})
  add_test(NAME docs_spec_fields_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_spec_fields_test.py
                   $<TARGET_FILE:tsm-tune> ${PROJECT_SOURCE_DIR})
  add_test(NAME docs_links_test
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/docs_links_test.py
                   ${PROJECT_SOURCE_DIR})
endif()

# The committed HTML reports in headless Chromium (tests/browser/, docs/browser_test.md):
# console errors, figures that do not load, the main table against the JSON beside it;
# the screenshots go to the test's folder. Skipped (77) only when chromium is missing.
if(EXISTS /usr/bin/python3)
  add_test(NAME browser_reports
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_reports.py
                   --repo ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/browser_reports)
  add_test(NAME browser_checker_selftest
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/selftest.py
                   --repo ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/browser_checker_selftest)
  set_tests_properties(browser_reports browser_checker_selftest PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser COST 30)
endif()
