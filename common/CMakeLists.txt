# common/: the ground floor (errors, parsing, math, atomic and temporary files, the signal handling that
# removes them). Everything may use it; it uses nothing of ours (its guard shadows every other header).
add_library(ft_common STATIC atomic_file.cpp temp_files.cpp)
ft_library(ft_common common)
# common/version.h: this build's version and the SUMO it links (header only, generated).
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/common/version.h @ONLY)
target_include_directories(ft_common PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
ft_pure_target(ft_common)
ft_common_target(ft_common)
ft_target_defaults(ft_common)
