# The commands as a library: tsm-tune's main() and the command-line fuzz
# harness (tests/fuzz/) link it.
add_library(tsm_cli STATIC
  commands/app.cc
  commands/analyze.cc
  commands/simulate.cc
  commands/tune.cc
  commands/robust.cc
  commands/progress.cc
  commands/merge.cc
  commands/study_options.cc
  commands/rates.cc
  commands/pick.cc
  commands/identify.cc
  commands/export.cc
  commands/command_hint.cc
  commands/load_spec.cc
  commands/excite.cc
  commands/falsify.cc
)
target_link_libraries(tsm_cli PUBLIC tsm::app CLI11::CLI11)
target_include_directories(tsm_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(tsm_cli PROPERTIES UNITY_BUILD ${TSM_UNITY_BUILD})
tsm_fuzz_coverage(tsm_cli)  # the option parsers (tests/fuzz/)

add_executable(tsm-tune tsm_tune.cc)
target_link_libraries(tsm-tune PRIVATE tsm_cli)
if(TSM_PCH)  # CLI11 and JSON are most of each command's compile time
  target_precompile_headers(tsm_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense>
                            <string> <vector>)
endif()

add_executable(tsm-paper-report paper_report.cc)
target_link_libraries(tsm-paper-report PRIVATE tsm::app CLI11::CLI11)
target_include_directories(tsm-paper-report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

include(GNUInstallDirs)
install(TARGETS tsm-tune tsm-paper-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
