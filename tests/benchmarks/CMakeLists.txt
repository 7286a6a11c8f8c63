# Google Benchmark targets (not CTest tests): run them by hand, see README "Performance".
foreach(bench simulation tuning robust)
  add_executable(tsm_bench_${bench} ${bench}_bench.cc)
  target_link_libraries(tsm_bench_${bench} PRIVATE tsm::app benchmark::benchmark)
  target_compile_definitions(tsm_bench_${bench} PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(tsm_bench_${bench} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
# The MuJoCo plant engine against raw mj_step calls.
add_executable(tsm_bench_mujoco mujoco_bench.cc)
target_link_libraries(tsm_bench_mujoco PRIVATE tsm::app MuJoCo::MuJoCo benchmark::benchmark)
target_include_directories(tsm_bench_mujoco PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tsm_bench_mujoco PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The own rigid-body dynamics (model/rigid_body_dynamics.h) against orocos-kdl's solvers.
add_executable(tsm_bench_dynamics dynamics_bench.cc)
target_link_libraries(tsm_bench_dynamics PRIVATE tsm::urdf benchmark::benchmark)
target_include_directories(tsm_bench_dynamics PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(tsm_bench_dynamics PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Identification of a 7-joint arm (identify/identification.h).
add_executable(tsm_bench_identify identify_bench.cc)
target_link_libraries(tsm_bench_identify PRIVATE tsm::identify tsm::urdf benchmark::benchmark)
target_include_directories(tsm_bench_identify PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The certified bound of the sampled law (study/spec_certificate.h).
add_executable(tsm_bench_certificate certificate_bench.cc)
target_link_libraries(tsm_bench_certificate PRIVATE tsm::app benchmark::benchmark)
target_compile_definitions(tsm_bench_certificate PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The falsifier's search (study/falsifier.h) against random sampling.
add_executable(tsm_bench_falsify falsify_bench.cc)
target_link_libraries(tsm_bench_falsify PRIVATE tsm::app benchmark::benchmark)
target_compile_definitions(tsm_bench_falsify PRIVATE TSM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
