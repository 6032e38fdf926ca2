# policy/: controllers, learning algorithms and trained models. Eigen only (see style.md).
add_library(ft_policy STATIC
  common/atomic_file.cpp common/steering_actuator.cpp common/temp_files.cpp
  classic/classic_controller.cpp classic/local_reference.cpp classic/linear_model.cpp classic/qp_admm.cpp
  classic/pure_pursuit.cpp classic/stanley.cpp classic/lqr.cpp classic/mpc.cpp
  learning/observation.cpp learning/mlp.cpp learning/optim.cpp learning/components.cpp learning/environment.cpp learning/checkpoint_io.cpp learning/ddpg.cpp learning/train_loop.cpp learning/ppo.cpp
  learning/learned_controller.cpp
  controller_factory.cpp controller_registry.cpp)
ft_library(ft_policy policy)
target_link_libraries(ft_policy PUBLIC Eigen3::Eigen Threads::Threads)  # the overlapped training loop
ft_pure_target(ft_policy)
ft_policy_target(ft_policy)

# Proof that the guard holds: policy code that includes a plugin/ header must fail to build (a test).
add_library(ft_policy_guard_probe STATIC EXCLUDE_FROM_ALL guard_probe.cpp)
target_link_libraries(ft_policy_guard_probe PRIVATE Eigen3::Eigen)
target_include_directories(ft_policy_guard_probe PRIVATE ${PROJECT_SOURCE_DIR})
ft_policy_target(ft_policy_guard_probe)
ft_target_defaults(ft_policy)
