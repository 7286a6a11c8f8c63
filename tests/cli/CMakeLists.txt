# CLI tests run the tsm-tune executable, whose path they get as TSM_TUNE_EXE.
function(tsm_add_cli_test name source)
  tsm_add_test(${name} ${source} tsm::app)
  target_compile_definitions(${name} PRIVATE TSM_TUNE_EXE="$<TARGET_FILE:tsm-tune>")
  add_dependencies(${name} tsm-tune)
endfunction()

tsm_add_cli_test(cli_bad_input_test bad_input_test.cc)
tsm_add_cli_test(cli_analyze_test analyze_test.cc)
tsm_add_cli_test(cli_simulate_test simulate_test.cc)
tsm_add_cli_test(cli_main_test main_test.cc)
tsm_add_cli_test(cli_tune_test tune_test.cc)
tsm_add_cli_test(cli_robust_test robust_test.cc)
tsm_add_cli_test(cli_urdf_spec_test urdf_spec_test.cc)
tsm_add_cli_test(cli_rates_test rates_test.cc)
tsm_add_cli_test(cli_pareto_test pareto_test.cc)
tsm_add_cli_test(cli_export_test export_test.cc)
target_link_libraries(cli_export_test PRIVATE yaml-cpp)

# `tsm-tune export --format cpp` at build time: headers of committed gains
# files (the paper task's 2-DOF and the Panda's 7-DOF tuned gains, and one per
# other law) in the build tree, each compiled alone as C++11 with strict
# warnings (dependency-free, include-once) and all of them in
# cli_export_header_test, which checks OuterLoop against the library.
set(export_dir ${CMAKE_CURRENT_BINARY_DIR}/exported)
file(MAKE_DIRECTORY ${export_dir})
set(export_headers)
set(export_checks)
foreach(gains
    reports/yu2005_tune/yu2005_fig4_tune.gains.json
    reports/panda/panda_tune.gains.json
    tests/cli/data/double_power_tsm.gains.json
    tests/cli/data/boundary_layer_tsm.gains.json
    tests/cli/data/discontinuous_tsm.gains.json)
  get_filename_component(stem ${gains} NAME)
  string(REPLACE ".gains.json" "" stem ${stem})
  set(header ${export_dir}/${stem}.h)
  add_custom_command(OUTPUT ${header}
    COMMAND tsm-tune export ${PROJECT_SOURCE_DIR}/${gains} --format cpp -o ${header}
    DEPENDS tsm-tune ${PROJECT_SOURCE_DIR}/${gains}
    COMMENT "tsm-tune export ${gains} --format cpp"
    VERBATIM)
  set(check ${export_dir}/${stem}_check.cc)
  file(CONFIGURE OUTPUT ${check} CONTENT "#include \"${stem}.h\"\n#include \"${stem}.h\"  // #pragma once\n")
  list(APPEND export_headers ${header})
  list(APPEND export_checks ${check})
endforeach()
add_custom_target(cli_export_headers DEPENDS ${export_headers})
add_library(cli_export_header_check OBJECT ${export_checks})
add_dependencies(cli_export_header_check cli_export_headers)
set_target_properties(cli_export_header_check PROPERTIES CXX_STANDARD 11 CXX_EXTENSIONS OFF)
target_include_directories(cli_export_header_check PRIVATE ${export_dir})
target_compile_options(cli_export_header_check PRIVATE -Wall -Wextra -Werror -Wpedantic -Wshadow
  -Wconversion -Wsign-conversion -Wdouble-promotion -Wold-style-cast
  $<$<CXX_COMPILER_ID:GNU>:-Wuseless-cast>)  # gcc's only (the TSM_FUZZ build is clang)
tsm_add_test(cli_export_header_test export_header_test.cc tsm::app)
target_include_directories(cli_export_header_test PRIVATE ${export_dir})
target_compile_options(cli_export_header_test PRIVATE -Wall -Wextra -Werror)
add_dependencies(cli_export_header_test cli_export_header_check)
tsm_add_cli_test(cli_identify_test identify_test.cc)
tsm_add_cli_test(cli_excite_test excite_test.cc)
tsm_add_cli_test(cli_falsify_test falsify_test.cc)
