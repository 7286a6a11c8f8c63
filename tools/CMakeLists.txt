add_executable(tsm-tune
  tsm_tune.cc
  commands/analyze.cc
  commands/simulate.cc
)
target_link_libraries(tsm-tune PRIVATE tsm::app CLI11::CLI11)
