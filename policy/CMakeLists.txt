# policy/: controllers, learning algorithms and trained models. Eigen only (see docs/design.md, Layers).

# The controller interface: the tracking state, the steering actuator's model, the longitudinal law.
add_library(ft_control STATIC control/steering_actuator.cpp control/longitudinal.cpp control/actuator_estimate.cpp)
ft_library(ft_control control)

# The classic controllers.
add_library(ft_controllers STATIC
  classic/classic_controller.cpp classic/local_reference.cpp classic/linear_model.cpp classic/qp_admm.cpp
  classic/pure_pursuit.cpp classic/stanley.cpp classic/lqr.cpp classic/mpc.cpp classic/dynamic_model.cpp)
ft_library(ft_controllers controllers)
target_link_libraries(ft_controllers PUBLIC ft_control ft_common Eigen3::Eigen)

# Learning: networks, optimisers, DDPG/TD3, PPO and their training loops; no tracking state.
add_library(ft_learning STATIC
  learning/mlp.cpp learning/optim.cpp learning/components.cpp learning/environment.cpp learning/checkpoint_io.cpp
  learning/ddpg.cpp learning/ddpg_checkpoint.cpp learning/train_loop.cpp learning/ppo.cpp
  learning/ppo_checkpoint.cpp)
ft_library(ft_learning learning)
target_link_libraries(ft_learning PUBLIC ft_common Eigen3::Eigen Threads::Threads)  # the overlapped training loop

# The learned controllers, the registry of every controller and the safety shield.
add_library(ft_policy STATIC learned/observation.cpp learned/learned_controller.cpp learned/action_map.cpp
                             controller_factory.cpp controller_registry.cpp safety/shield.cpp)
ft_library(ft_policy policy)
target_link_libraries(ft_policy PUBLIC ft_controllers ft_learning ft_control ft_common Eigen3::Eigen)

foreach(_t ft_control ft_controllers ft_learning ft_policy)
  ft_pure_target(${_t})
  ft_policy_target(${_t})
  ft_target_defaults(${_t})
endforeach()

# Proof that the guard holds: policy code that includes a plugin/ header must fail to build (a test).
add_library(ft_policy_guard_probe STATIC EXCLUDE_FROM_ALL guard_probe.cpp)
target_link_libraries(ft_policy_guard_probe PRIVATE Eigen3::Eigen)
target_include_directories(ft_policy_guard_probe PRIVATE ${PROJECT_SOURCE_DIR})
ft_policy_target(ft_policy_guard_probe)
