# plugin/: the layers that fill the tracking state, bottom up.

# Pure math: Eigen only (the guard makes a SUMO or PROJ include a compile error).
add_library(ft_geometry STATIC geometry/bspline_fit.cpp geometry/reference_line.cpp geometry/corner_rounding.cpp geometry/path_matcher.cpp
                               geometry/frenet.cpp geometry/curves.cpp geometry/polyline_clean.cpp geometry/lane_pose.cpp)
ft_library(ft_geometry geometry)
target_link_libraries(ft_geometry PUBLIC Eigen3::Eigen ft_common)
ft_pure_target(ft_geometry)
ft_target_defaults(ft_geometry)

add_library(ft_vehicle STATIC vehicle/vehicle_model.cpp)
ft_library(ft_vehicle vehicle)
target_link_libraries(ft_vehicle PUBLIC Eigen3::Eigen ft_control)
ft_pure_target(ft_vehicle)
ft_target_defaults(ft_vehicle)

# Tracking: the state builder, metrics and the offline harness (pure as well).
add_library(ft_tracking STATIC tracking/speed_profile.cpp tracking/state_builder.cpp tracking/metrics.cpp tracking/reward.cpp
                               tracking/offline_run.cpp)
ft_library(ft_tracking tracking)
target_link_libraries(ft_tracking PUBLIC ft_geometry ft_vehicle ft_control)
ft_pure_target(ft_tracking)
ft_target_defaults(ft_tracking)

# Proof that the guard holds: this target includes SUMO from pure code and must fail to build (a test).
add_library(ft_guard_probe STATIC EXCLUDE_FROM_ALL geometry/guard_probe.cpp)
target_link_libraries(ft_guard_probe PRIVATE Eigen3::Eigen)
ft_pure_target(ft_guard_probe)

# The SUMO session: the only code that talks to SUMO.
add_library(ft_sumo STATIC sumo/session.cpp sumo/session_libsumo.cpp sumo/session_traci.cpp sumo/sumo_process.cpp
                           sumo/sumo_log.cpp sumo/geo.cpp)
ft_library(ft_sumo sumo)
# libsumo.h and libtraci.h declare the same names: never in one unity source.
set_source_files_properties(sumo/session_libsumo.cpp sumo/session_traci.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(ft_sumo PUBLIC ft_common PRIVATE SUMO::libsumocpp SUMO::libtracicpp ${FT_SUMO_PROJ})
if(FT_SUMO_BUNDLED_PROJ)
  target_compile_definitions(ft_sumo PRIVATE FT_PROJ_BEFORE_8=1)  # the wheel's PROJ 6.3
endif()
configure_file(sumo/sumo_build.h.in ${PROJECT_BINARY_DIR}/generated_sumo/plugin/sumo/sumo_build.h @ONLY)
target_include_directories(ft_sumo PRIVATE ${PROJECT_BINARY_DIR}/generated_sumo)
ft_target_defaults(ft_sumo)

# Scenarios and episodes: files in, SUMO through ft_sumo.
add_library(ft_scenario STATIC scenario/yaml_reader.cpp scenario/net_file.cpp scenario/net_draw.cpp scenario/scenario.cpp
                               scenario/plain_run.cpp scenario/route_reference.cpp scenario/reference_stats.cpp scenario/episode.cpp scenario/criteria.cpp scenario/gps_track.cpp
                               scenario/sumo_env.cpp scenario/sumo_net.cpp scenario/fleet.cpp scenario/route_prefetch.cpp
                               scenario/bundled.cpp scenario/controller_choice.cpp scenario/metrics_json.cpp
                               scenario/traffic_sensor.cpp scenario/episode_placement.cpp scenario/lane_choice.cpp
                               scenario/ego_conditions.cpp scenario/car_file.cpp)
ft_library(ft_scenario cosim)
target_link_libraries(ft_scenario PUBLIC ft_sumo ft_tracking ft_geometry ft_vehicle ft_policy ft_learning ft_control
                      ft_common yaml-cpp nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml)
ft_target_defaults(ft_scenario)

# Open MPI for parallel training rollouts (used only when the process is started by mpirun); optional.
if(FRENETTRACK_WITH_MPI)
  add_library(ft_parallel STATIC parallel/mpi_world.cpp)
  target_link_libraries(ft_parallel PUBLIC ft_common PRIVATE MPI::MPI_CXX)
else()
  add_library(ft_parallel STATIC parallel/mpi_world_none.cpp)
  target_link_libraries(ft_parallel PUBLIC ft_common)
endif()
ft_library(ft_parallel parallel)
ft_target_defaults(ft_parallel)

# A child process that does one piece of work (a run, a training) or serves requests, so that SUMO dying
# ends it and not its parent.
add_library(ft_isolation STATIC isolation/isolated.cpp isolation/worker_child.cpp)
ft_library(ft_isolation isolation)
target_link_libraries(ft_isolation PUBLIC ft_common)
ft_target_defaults(ft_isolation)

# Training: the config, the learner, the rollout ranks, surviving SUMO's aborts.
add_library(ft_training STATIC training/config.cpp training/state.cpp training/rollouts.cpp training/learner.cpp
                               training/train.cpp training/sumo_aborts.cpp training/agents.cpp)
ft_library(ft_training training)
target_link_libraries(ft_training PUBLIC ft_scenario ft_sumo ft_tracking ft_vehicle ft_policy ft_learning ft_parallel
                      ft_isolation ft_common nlohmann_json::nlohmann_json Eigen3::Eigen)
ft_target_defaults(ft_training)

# Evaluation: eval's grid of runs, tuning, recordings and their replay, plots.
add_library(ft_evaluation STATIC evaluation/eval.cpp evaluation/tune.cpp evaluation/recording.cpp evaluation/replay.cpp
                                 evaluation/run_scenario.cpp evaluation/identify.cpp
                                 evaluation/plots.cpp)
ft_library(ft_evaluation evaluation)
target_link_libraries(ft_evaluation PUBLIC ft_scenario ft_sumo ft_tracking ft_geometry ft_vehicle ft_policy ft_controllers ft_control ft_isolation ft_common Eigen3::Eigen
                      nlohmann_json::nlohmann_json PRIVATE pugixml::pugixml)
ft_target_defaults(ft_evaluation)

# The command line on top.
add_library(ft_app STATIC app/cli.cpp app/run.cpp app/bench.cpp app/make_scenario.cpp app/bench_frenet.cpp app/bench_track.cpp app/frenet_csv.cpp app/bench_cosim.cpp app/test_runner.cpp app/bench_ddpg.cpp app/bench_common.cpp app/train_command.cpp app/bench_soak.cpp app/bench_train.cpp app/eval_command.cpp app/tune_command.cpp app/replay_command.cpp app/reference_command.cpp app/identify_command.cpp)
ft_library(ft_app app)
target_link_libraries(ft_app PUBLIC ft_evaluation ft_training ft_isolation ft_scenario ft_sumo ft_geometry ft_tracking ft_policy ft_learning
                      ft_common nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11 pugixml::pugixml ft_parallel)
ft_target_defaults(ft_app)

add_executable(frenettrack app/main.cpp)
target_link_libraries(frenettrack PRIVATE ft_app)
set_target_properties(frenettrack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
ft_target_defaults(frenettrack)
