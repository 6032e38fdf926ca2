# policy/: controllers, learning algorithms and trained models. Eigen only (see style.md).
add_library(ft_policy STATIC common/atomic_file.cpp)
target_include_directories(ft_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ft_policy PUBLIC Eigen3::Eigen)
ft_pure_target(ft_policy)
ft_target_defaults(ft_policy)
