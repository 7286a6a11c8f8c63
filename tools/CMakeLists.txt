add_executable(tsm-tune
  tsm_tune.cc
  commands/analyze.cc
  commands/simulate.cc
  commands/tune.cc
  commands/robust.cc
  commands/progress.cc
  commands/merge.cc
  commands/rates.cc
  commands/pick.cc
  commands/command_hint.cc
)
target_link_libraries(tsm-tune PRIVATE tsm::app CLI11::CLI11)

add_executable(tsm-paper-report paper_report.cc)
target_link_libraries(tsm-paper-report PRIVATE tsm::app CLI11::CLI11)
target_include_directories(tsm-paper-report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
