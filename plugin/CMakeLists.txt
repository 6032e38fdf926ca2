# plugin/: the layers that fill the tracking state, bottom up.

# Pure math: Eigen only (the guard makes a SUMO or PROJ include a compile error).
# (geometry and vehicle targets are added here as they land)

# The SUMO session: the only code that talks to SUMO.
add_library(ft_sumo STATIC sumo/session.cpp sumo/session_libsumo.cpp)
target_include_directories(ft_sumo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ft_sumo PUBLIC ft_policy PRIVATE SUMO::libsumocpp PROJ::proj)
ft_target_defaults(ft_sumo)

# Scenarios and episodes: files in, SUMO through ft_sumo.
add_library(ft_scenario STATIC scenario/yaml_reader.cpp scenario/net_file.cpp scenario/scenario.cpp
                               scenario/plain_run.cpp)
target_include_directories(ft_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ft_scenario PUBLIC ft_sumo ft_policy yaml-cpp PRIVATE pugixml::pugixml)
ft_target_defaults(ft_scenario)

# The command line on top.
configure_file(app/version.h.in ${PROJECT_BINARY_DIR}/generated/plugin/app/version.h @ONLY)
add_library(ft_app STATIC app/cli.cpp)
target_include_directories(ft_app PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(ft_app PUBLIC ft_scenario PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
ft_target_defaults(ft_app)

add_executable(frenettrack app/main.cpp)
target_link_libraries(frenettrack PRIVATE ft_app)
set_target_properties(frenettrack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
ft_target_defaults(frenettrack)
