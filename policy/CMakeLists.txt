# policy/: controllers, learning algorithms and trained models. Eigen only (see style.md).
add_library(ft_policy INTERFACE)
target_include_directories(ft_policy INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(ft_policy INTERFACE Eigen3::Eigen)
