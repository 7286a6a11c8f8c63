set(CMAKE_UNITY_BUILD ${TSM_UNITY_BUILD})  # every library here (CMakeLists.txt)

# The core library: model → control → design → sim (no JSON, no I/O).
add_library(tsm_core
  tsm/common/error.cc
  tsm/common/random.cc
  tsm/common/thread_pool.cc
  tsm/model/manipulator.cc
  tsm/model/hong2002_two_link.cc
  tsm/model/planar_2r.cc
  tsm/model/torque_limit.cc
  tsm/reference/sinusoid_reference.cc
  tsm/reference/quintic_reference.cc
  tsm/reference/tabulated_reference.cc
  tsm/control/sliding_surface.cc
  tsm/control/law_descriptor.cc
  tsm/control/law_registry.cc
  tsm/control/reaching_laws/discontinuous.cc
  tsm/control/reaching_laws/boundary_layer.cc
  tsm/control/reaching_laws/continuous.cc
  tsm/control/reaching_laws/double_power.cc
  tsm/control/tsm_controller.cc
  tsm/design/design_error.cc
  tsm/design/robustness_bounds.cc
  tsm/design/inverse_design.cc
  tsm/design/settling_time.cc
  tsm/design/disturbance_bound.cc
  tsm/design/lumped_disturbance.cc
  tsm/design/analysis.cc
  tsm/sim/disturbance.cc
  tsm/sim/closed_loop.cc
  tsm/sim/controller_hardware.cc
  tsm/sim/simulation_options.cc
  tsm/sim/simulation_resolution.cc
  tsm/sim/simulator.cc
  tsm/sim/metrics.cc
  tsm/sim/accuracy_specs.cc
  tsm/sim/trajectory.cc
  tsm/model/friction.cc
  tsm/model/frictional_manipulator.cc
  tsm/design/interval.cc
  tsm/design/sampled_error_map.cc
  tsm/design/invariant_paving.cc
  tsm/design/sampled_certificate.cc
  tsm/design/inverse_dynamics_drift.cc
  tsm/design/arm_certificate.cc
  tsm/sim/measurement_bounds.cc
  tsm/sim/metric_table.cc
  tsm/sim/sample_schedule.cc
  tsm/sim/simulation_run.cc
  tsm/sim/fixed_step_driver.cc
  tsm/sim/adaptive_driver.cc
  tsm/sim/sampled_driver.cc
  tsm/design/coupling_extra.cc
  tsm/design/arm_entry.cc
  tsm/design/tube_memory.cc
  tsm/design/levant_error_set.cc
  tsm/model/rigid_body_dynamics.cc
)
# A simulation run's per-stage loops (the RK4 combinations, the copies into
# and out of the state) stay scalar: a vector load of entries just stored one
# by one (q̈ by the plant) is not forwarded from the store buffer and stalls
# every stage, which costs more than the vector arithmetic saves. (Files with
# options of their own are compiled outside the unity batches.)
set_source_files_properties(tsm/sim/simulation_run.cc tsm/sim/fixed_step_driver.cc
  tsm/sim/adaptive_driver.cc tsm/sim/sampled_driver.cc PROPERTIES COMPILE_OPTIONS -fno-tree-vectorize)
target_include_directories(tsm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tsm_core PUBLIC Eigen3::Eigen Boost::headers Threads::Threads)
add_library(tsm::core ALIAS tsm_core)

# Serial arms from URDF (model layer), dynamics by orocos-kdl. A library of
# its own: kdl_parser brings ROS's shared libraries, which nothing else needs.
add_library(tsm_urdf tsm/model/urdf_document.cc tsm/model/urdf_chain.cc tsm/model/urdf_manipulator.cc)
target_include_directories(tsm_urdf SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(tsm_urdf PUBLIC tsm::core ${orocos_kdl_LIBRARIES} PRIVATE
  urdfdom::urdfdom_model console_bridge::console_bridge tinyxml2::tinyxml2)
add_library(tsm::urdf ALIAS tsm_urdf)

# MuJoCo as the plant engine (sim layer) for URDF arms: a library of its own,
# like tsm::urdf, so that only what simulates with it links MuJoCo.
add_library(tsm_mujoco tsm/sim/mujoco_engine.cc)
target_link_libraries(tsm_mujoco PUBLIC tsm::urdf PRIVATE MuJoCo::MuJoCo)
add_library(tsm::mujoco ALIAS tsm_mujoco)

# The tuner: NLopt and Ceres stages on top of the simulator.
add_library(tsm_tune
  tsm/tune/bound_coordinates.cc
  tsm/tune/parameterization.cc
  tsm/tune/tuning_problem.cc
  tsm/tune/feasibility.cc
  tsm/tune/evaluator.cc
  tsm/tune/nlopt_stages.cc
  tsm/tune/ceres_stage.cc
  tsm/tune/candidate_cutoff.cc
  tsm/tune/evolution_stage.cc
  tsm/tune/pareto_search.cc
  tsm/tune/search_problem.cc
  tsm/tune/pareto_tuner.cc
  tsm/tune/pareto_front.cc
  tsm/tune/tuner.cc
  tsm/tune/tuning_status.cc
  tsm/tune/candidate_certificate.cc
  tsm/tune/batch_cmaes.cc
  tsm/tune/objective_weights.cc
)
target_link_libraries(tsm_tune PUBLIC tsm::core PRIVATE NLopt::nlopt Ceres::ceres Pagmo::pagmo Threads::Threads)
add_library(tsm::tune ALIAS tsm_tune)

# Monte-Carlo robustness studies on top of the simulator.
add_library(tsm_robust
  tsm/robust/sampling.cc
  tsm/robust/sample_run.cc
  tsm/robust/statistics.cc
  tsm/robust/realisation.cc
  tsm/robust/falsify_space.cc
)
target_link_libraries(tsm_robust PUBLIC tsm::core Threads::Threads)
add_library(tsm::robust ALIAS tsm_robust)

# Identification from robot logs: zero-phase filtering and differentiation,
# the inverse-dynamics regressor, the estimate (Ceres refinement).
add_library(tsm_identify
  tsm/identify/zero_phase_filter.cc
  tsm/identify/inertial_parameters.cc
  tsm/identify/regressor.cc
  tsm/identify/compressed_least_squares.cc
  tsm/identify/newey_west.cc
  tsm/identify/identification.cc
  tsm/identify/excitation.cc
  tsm/identify/parameter_map.cc
)
target_link_libraries(tsm_identify PUBLIC tsm::core PRIVATE Liquid::Liquid Ceres::ceres NLopt::nlopt)
add_library(tsm::identify ALIAS tsm_identify)

# JSON read with messages that name the file and the JSON path: below every
# layer that reads or writes JSON, so that none needs the spec layer for it.
add_library(tsm_json tsm/json/json_node.cc tsm/json/json_file.cc)
target_link_libraries(tsm_json PUBLIC tsm::core nlohmann_json::nlohmann_json)
add_library(tsm::json ALIAS tsm_json)

# Problem specs: JSON → library objects (the tuning and robustness sections
# resolve into the tuner's and the study's inputs).
add_library(tsm_spec
  tsm/spec/manipulator_spec.cc
  tsm/spec/reference_spec.cc
  tsm/spec/disturbance_spec.cc
  tsm/spec/controller_spec.cc
  tsm/spec/simulation_spec.cc
  tsm/spec/problem_spec.cc
  tsm/spec/engine_spec.cc
  tsm/spec/tuning_spec.cc
  tsm/spec/robustness_spec.cc
  tsm/spec/design_spec.cc
  tsm/spec/gains_spec.cc
  tsm/spec/identification_spec.cc
  tsm/spec/excitation_spec.cc
  tsm/spec/model_registry.cc
)
target_link_libraries(tsm_spec PUBLIC tsm::json tsm::urdf tsm::tune tsm::robust tsm::identify
  PRIVATE tsm::mujoco)
add_library(tsm::spec ALIAS tsm_spec)

# File formats: atomic writes, trajectory CSV, metrics JSON, the study checkpoint.
add_library(tsm_io
  tsm/io/atomic_file.cc
  tsm/io/trajectory_csv.cc
  tsm/io/joint_metrics_json.cc
  tsm/io/robust_checkpoint.cc
  tsm/io/log_csv.cc
  tsm/io/scenario_json.cc
  tsm/io/checkpoint_record.cc
  tsm/io/checksummed_lines.cc
  tsm/io/json_diff.cc
  tsm/io/shard.cc
)
target_link_libraries(tsm_io PUBLIC tsm::json tsm::robust tsm::identify PRIVATE ZLIB::ZLIB Csv::Csv)
add_library(tsm::io ALIAS tsm_io)

# Studies: simulate a spec, step-halving check, robustness studies (run,
# resume, merge, replay), the paper's example. Typed results; no formatting.
add_library(tsm_study
  tsm/study/spec_simulation.cc
  tsm/study/spec_analysis.cc
  tsm/study/spec_tuning.cc
  tsm/study/convergence_check.cc
  tsm/study/robust_study.cc
  tsm/study/robust_run.cc
  tsm/study/robust_replay.cc
  tsm/study/robust_merge.cc
  tsm/study/study_config.cc
  tsm/study/rate_sweep.cc
  tsm/study/pareto_file.cc
  tsm/study/robust_summary.cc
  tsm/study/gains_file.cc
  tsm/study/paper_study.cc
  tsm/study/identification_study.cc
  tsm/study/spec_certificate.cc
  tsm/study/spec_margin.cc
  tsm/study/falsifier.cc
  tsm/study/spec_rates.cc
  tsm/study/spec_pareto.cc
  tsm/study/pareto_pick.cc
)
target_link_libraries(tsm_study PUBLIC tsm::spec tsm::io)
add_library(tsm::study ALIAS tsm_study)

# Presentation: tables, JSON, SVG (gnuplot) and HTML, the paper report.
add_library(tsm_report
  tsm/report/analysis_report.cc
  tsm/report/joint_panels.cc
  tsm/report/engine_comparison.cc
  tsm/report/simulation_report.cc
  tsm/report/convergence_report.cc
  tsm/report/tuning_report.cc
  tsm/report/gains_export.cc
  tsm/report/robust_summary_report.cc
  tsm/report/robust_figures.cc
  tsm/report/robust_report.cc
  tsm/report/html.cc
  tsm/report/rate_report.cc
  tsm/report/pareto_report.cc
  tsm/report/replay_figures.cc
  tsm/report/replay_summary.cc
  tsm/report/gnuplot.cc
  tsm/report/paper_report.cc
  tsm/report/model_report.cc
  tsm/report/identified_urdf.cc
  tsm/report/identification_report.cc
  tsm/report/excitation_report.cc
  tsm/report/certificate_report.cc
  tsm/report/falsify_report.cc
)
target_link_libraries(tsm_report PUBLIC tsm::study PRIVATE yaml-cpp)
add_library(tsm::report ALIAS tsm_report)

# The JSON layers parse nlohmann/json and Eigen once, not once per source
# file (most of their compile time is those headers).
if(TSM_PCH)
  target_precompile_headers(tsm_spec PRIVATE <nlohmann/json.hpp> <Eigen/Dense> <map> <memory>
                            <optional> <string> <vector>)
  foreach(lib tsm_io tsm_study tsm_report)
    target_precompile_headers(${lib} REUSE_FROM tsm_spec)
  endforeach()
endif()
# The readers (spec, gains file, checkpoint) and the layers sharing their
# precompiled header, whose flags must match.
tsm_fuzz_coverage(tsm_spec tsm_io tsm_study tsm_report)
tsm_sanitized_at_O2(tsm_core tsm_urdf tsm_mujoco tsm_tune tsm_robust tsm_identify)

# Everything the executables use.
add_library(tsm_app INTERFACE)
target_link_libraries(tsm_app INTERFACE tsm::report)
add_library(tsm::app ALIAS tsm_app)
