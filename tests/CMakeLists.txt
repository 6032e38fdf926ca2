# Tests mirror the code's folders. Labels: unit (pure, fast), sumo (real SUMO, headless), slow.
include(GoogleTest)
add_library(ft_test_util STATIC common/test_util.cpp)
target_include_directories(ft_test_util PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ft_test_util PUBLIC GTest::gtest)
target_compile_definitions(ft_test_util PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                FT_BINARY="$<TARGET_FILE:frenettrack>")

set(FT_TEST_ENV "SUMO_HOME=${FRENETTRACK_SUMO_HOME}")

# ft_add_test(NAME LABEL SOURCES... LIBS ...): one gtest binary, every test case registered with ctest.
function(ft_add_test name label)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} ft_test_util GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             FT_BUILT_SUMO_VERSION="${FRENETTRACK_SUMO_VERSION}")
  ft_target_defaults(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT "${FT_TEST_ENV}" DISCOVERY_TIMEOUT 30)
  set_property(GLOBAL APPEND PROPERTY FT_TESTS_${label} ${name})
endfunction()

ft_add_test(cli_test unit SOURCES app/cli_test.cpp LIBS ft_app)
ft_add_test(isolated_test unit SOURCES app/isolated_test.cpp LIBS ft_isolation)
add_dependencies(cli_test frenettrack)
target_compile_definitions(cli_test PRIVATE FT_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
ft_add_test(scenario_test unit SOURCES scenario/scenario_test.cpp LIBS ft_scenario)
ft_add_test(net_draw_test unit SOURCES scenario/net_draw_test.cpp LIBS ft_scenario pugixml::pugixml)
ft_add_test(plain_run_test sumo SOURCES scenario/plain_run_test.cpp LIBS ft_scenario)
ft_add_test(sumo_net_test unit SOURCES scenario/sumo_net_test.cpp LIBS ft_scenario)
ft_add_test(fleet_test sumo SOURCES scenario/fleet_test.cpp LIBS ft_scenario nlohmann_json::nlohmann_json)
ft_add_test(route_prefetch_test unit SOURCES scenario/route_prefetch_test.cpp LIBS ft_scenario)
ft_add_test(gps_track_test unit SOURCES scenario/gps_track_test.cpp LIBS ft_scenario)
ft_add_test(reference_stats_test unit SOURCES scenario/reference_stats_test.cpp LIBS ft_scenario)
ft_add_test(ego_conditions_test unit SOURCES scenario/ego_conditions_test.cpp LIBS ft_scenario ft_learning)

ft_add_test(geometry_test unit SOURCES geometry/reference_line_test.cpp geometry/path_matcher_test.cpp geometry/polyline_clean_test.cpp
                                       geometry/frenet_test.cpp geometry/lane_pose_test.cpp geometry/corner_rounding_test.cpp
                                       LIBS ft_geometry)

# The layering is enforced by the build: pure code that includes SUMO must not compile.
add_test(NAME Layering.PureCodeCannotIncludeSumo
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ft_guard_probe)
set_tests_properties(Layering.PureCodeCannotIncludeSumo PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "pure FrenetTrack code .* may not include SUMO")
add_test(NAME Layering.PolicyCannotIncludePlugin
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ft_policy_guard_probe)
set_tests_properties(Layering.PolicyCannotIncludePlugin PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "plugin/geometry/frenet.h: policy/ code may not include plugin/ headers")

# common/ may include nothing of ours.
add_library(ft_common_guard_probe STATIC EXCLUDE_FROM_ALL layering/common_probe.cpp)
target_include_directories(ft_common_guard_probe PRIVATE ${PROJECT_SOURCE_DIR})
ft_common_target(ft_common_guard_probe)
add_test(NAME Layering.CommonCannotIncludeOurs
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ft_common_guard_probe)
set_tests_properties(Layering.CommonCannotIncludeOurs PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "policy/control/tracking_state.h: common/ code may include only common/ headers")
# Each library links exactly the libraries whose headers it includes (the link graph, not just includes).
add_test(NAME Layering.EachLibraryLinksWhatItIncludes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/layers.tsv)
add_test(NAME Layering.LinkCheckFailsOnABrokenGraph
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layers.py --self-test)
set_tests_properties(Layering.EachLibraryLinksWhatItIncludes Layering.LinkCheckFailsOnABrokenGraph PROPERTIES LABELS unit)

ft_add_test(vehicle_test unit SOURCES vehicle/vehicle_model_test.cpp LIBS ft_vehicle)
ft_add_test(controllers_test unit SOURCES policy/controllers_test.cpp LIBS ft_tracking ft_policy)
ft_add_test(shield_test unit SOURCES policy/shield_test.cpp LIBS ft_tracking ft_policy)
ft_add_test(observation_test unit SOURCES policy/observation_test.cpp LIBS ft_tracking ft_policy)
ft_add_test(learning_test unit SOURCES policy/learning_test.cpp LIBS ft_policy)
ft_add_test(tracking_test unit SOURCES tracking/tracking_test.cpp LIBS ft_tracking)
ft_add_test(episode_test sumo SOURCES scenario/episode_test.cpp LIBS ft_scenario)
ft_add_test(real_network_test sumo SOURCES scenario/real_network_test.cpp LIBS ft_scenario)
ft_add_test(corpus_test sumo SOURCES scenario/corpus_test.cpp LIBS ft_scenario ft_policy)
ft_add_test(bundled_test sumo SOURCES scenario/bundled_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(bundled_test frenettrack)
add_dependencies(plain_run_test frenettrack)
ft_add_test(test_runner_test sumo SOURCES app/test_runner_test.cpp LIBS pugixml::pugixml)
add_dependencies(test_runner_test frenettrack)
ft_add_test(recording_test sumo SOURCES app/recording_test.cpp LIBS ft_app)
ft_add_test(training_test sumo SOURCES training/training_test.cpp LIBS ft_training)
ft_add_test(evaluation_test sumo SOURCES evaluation/evaluation_test.cpp LIBS ft_evaluation)
ft_add_test(identify_test unit SOURCES evaluation/identify_test.cpp LIBS ft_evaluation)
ft_add_test(bench_cosim_test sumo SOURCES app/bench_cosim_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(recording_test PRIVATE FT_BINARY="$<TARGET_FILE:frenettrack>")
add_dependencies(recording_test frenettrack)
ft_add_test(run_output_test sumo SOURCES app/run_output_test.cpp LIBS ft_sumo nlohmann_json::nlohmann_json)
add_dependencies(run_output_test frenettrack)
# The no-MPI world from its source, so that it is tested in builds that have MPI too.
ft_add_test(mpi_world_none_test unit SOURCES app/mpi_world_none_test.cpp ${PROJECT_SOURCE_DIR}/plugin/parallel/mpi_world_none.cpp
            LIBS ft_policy)
ft_add_test(train_test sumo SOURCES app/train_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(train_test PRIVATE FT_BINARY="$<TARGET_FILE:frenettrack>" FT_MPIEXEC="${MPIEXEC_EXECUTABLE}"
                                              FT_WITH_MPI=$<BOOL:${FRENETTRACK_WITH_MPI}>)
add_dependencies(train_test frenettrack)
ft_add_test(bad_input_test sumo SOURCES app/bad_input_test.cpp LIBS ft_test_util ft_policy)
target_compile_definitions(bad_input_test PRIVATE FT_BINARY="$<TARGET_FILE:frenettrack>")
add_dependencies(bad_input_test frenettrack)
ft_add_test(fuzz_regression_test unit SOURCES fuzz/regression_test.cpp LIBS ft_fuzz_targets)
ft_add_test(sumo_failure_test sumo SOURCES scenario/sumo_failure_test.cpp LIBS ft_test_util nlohmann_json::nlohmann_json)
target_compile_definitions(sumo_failure_test PRIVATE FT_BINARY="$<TARGET_FILE:frenettrack>")
add_dependencies(sumo_failure_test frenettrack)

# Memory stays flat over episode resets (the benchmark exits 1 past the budget); docs/reliability.md quotes the
# 1,000-episode figures of the same command.
foreach(backend libsumo traci)
  add_test(NAME Soak.FlatMemoryOverResets_${backend}
           COMMAND frenettrack bench soak --episodes 300 --backend ${backend} --max-growth-mb 10)
  set_tests_properties(Soak.FlatMemoryOverResets_${backend} PROPERTIES LABELS sumo ENVIRONMENT "${FT_TEST_ENV}")
endforeach()

# `cmake --build B --target unit_tests` builds just what `ctest -L unit` runs (the sanitized CI job).
get_property(_unit_tests GLOBAL PROPERTY FT_TESTS_unit)
add_custom_target(unit_tests DEPENDS ${_unit_tests} frenettrack)

# The README's C++ block compiles against the source tree as written.
add_test(NAME Readme.CppExampleCompiles
         COMMAND bash -c "sed -n '/^```cpp$/,/^```$/p' README.md | sed '1d;$d' | '${CMAKE_CXX_COMPILER}' -std=c++17 -fsyntax-only -I'${PROJECT_SOURCE_DIR}' -I'$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,' -I'>' -x c++ -"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(Readme.CppExampleCompiles PROPERTIES LABELS "unit")

# The Python module's tests (pytest, real SUMO), one ctest entry per file.
if(FRENETTRACK_PYTHON)
  # The Python tests run in the test set-up's virtual environment (the same /usr/bin/python3, with
  # gymnasium from scripts/requirements-test.txt), so they check the real gymnasium; without one, Debian's
  # Python and gymnasium's stand-in.
  if(EXISTS "${PROJECT_SOURCE_DIR}/.venv/bin/python")
    set(FT_TEST_PYTHON "${PROJECT_SOURCE_DIR}/.venv/bin/python")
    set(FT_REQUIRE_GYMNASIUM 1)
  else()
    set(FT_TEST_PYTHON "${Python_EXECUTABLE}")
    set(FT_REQUIRE_GYMNASIUM 0)
  endif()
  file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_t IN LISTS _py_tests)
    get_filename_component(_n ${_t} NAME_WE)
    add_test(NAME Python.${_n} COMMAND ${FT_TEST_PYTHON} -m pytest -q -p no:cacheprovider ${_t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(Python.${_n} PROPERTIES LABELS "python;sumo" ENVIRONMENT
                         "${FT_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;FT_BINARY=$<TARGET_FILE:frenettrack>;FT_REQUIRE_GYMNASIUM=${FT_REQUIRE_GYMNASIUM}")
  endforeach()
endif()
if(FRENETTRACK_PYTHON)
  # python/examples/quickstart.py runs as written.
  add_test(NAME Python.QuickstartExample COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/python/examples/quickstart.py)
  set_tests_properties(Python.QuickstartExample PROPERTIES LABELS "python;sumo"
                       ENVIRONMENT "${FT_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
                       PASS_REGULAR_EXPRESSION "mpc: [0-9]+ steps, ended by route end, lateral rmse 0\\.0[0-9]+ m, 0 collisions")
  # python/examples/train_sb3_ddpg.py, with a short budget, in the test set-up's venv (which has it).
  if(FT_REQUIRE_GYMNASIUM)
    set(_sb3_dir ${PROJECT_BINARY_DIR}/sb3_example)
    add_test(NAME Python.Sb3Example
             COMMAND bash -c "rm -rf '${_sb3_dir}' && mkdir -p '${_sb3_dir}' && cd '${_sb3_dir}' && '${FT_TEST_PYTHON}' '${PROJECT_SOURCE_DIR}/python/examples/train_sb3_ddpg.py' '${PROJECT_SOURCE_DIR}/scenarios/default.yaml' 1000 && test -s ddpg_frenettrack_sb3.zip && echo 'model saved'")
    set_tests_properties(Python.Sb3Example PROPERTIES LABELS "python;sumo"
                         ENVIRONMENT "${FT_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1"
                         PASS_REGULAR_EXPRESSION "stable-baselines3 DDPG, 1000 steps: [0-9]+ steps driven, ended by [a-z ]+, lateral rmse [0-9.]+ m\nmodel saved")
  endif()
  # The README's Python block, as written, from the repository root (it trains Stable-Baselines3's DDPG).
  if(FT_REQUIRE_GYMNASIUM)
    add_test(NAME Python.ReadmeExample
             COMMAND bash -c "sed -n '/^```python$/,/^```$/p' README.md | sed '1d;$d' | '${FT_TEST_PYTHON}' -"
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(Python.ReadmeExample PROPERTIES LABELS "python;sumo"
                         ENVIRONMENT "${FT_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1"
                         PASS_REGULAR_EXPRESSION "route end 0\\.0[0-9]+\nlearned 1000 steps")
  endif()
  # `pip install .` into a fresh venv (pyproject.toml, scikit-build-core): the package, its data and the
  # command work from another folder with no PYTHONPATH. A second build of the tree, mostly from ccache.
  add_test(NAME Python.PipInstall COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_pip_install.sh)
  set_tests_properties(Python.PipInstall PROPERTIES LABELS "python;sumo;slow" RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "installed 0\\.1\\.0 SUMO [0-9.]+\n.*mpc: [0-9]+ steps, ended by route end.*\nended      route end")
  # `cmake --install` puts an importable package under the prefix (and the build's copy is not the one used).
  set(_prefix ${PROJECT_BINARY_DIR}/install_test)
  add_test(NAME Python.InstalledModuleImports
           COMMAND bash -c "rm -rf '${_prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${_prefix}' >/dev/null && cd / && PYTHONPATH='${_prefix}/${FT_PYTHON_SITE}' '${Python_EXECUTABLE}' -c 'import frenettrack, sys; assert frenettrack.__file__.startswith(sys.argv[1]), frenettrack.__file__; env = frenettrack.Env(sys.argv[2]); obs, _ = env.reset(); env.close(); print(\"installed ok\", obs.shape)' '${_prefix}' '${PROJECT_SOURCE_DIR}/scenarios/default.yaml'")
  set_tests_properties(Python.InstalledModuleImports PROPERTIES LABELS "python;sumo" ENVIRONMENT "${FT_TEST_ENV}"
                       PASS_REGULAR_EXPRESSION "installed ok \\(21,\\)")
endif()

# A project of its own builds against the installed CMake package and uses its controller by name.
add_test(NAME Package.DownstreamProjectUsesItsControllerByName
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/downstream_test)
set_tests_properties(Package.DownstreamProjectUsesItsControllerByName PROPERTIES LABELS "sumo;slow"
                     ENVIRONMENT "${FT_TEST_ENV}" PASS_REGULAR_EXPRESSION "downstream ok" TIMEOUT 900)

# The Debian package, from its own portable build (a few minutes: it compiles the libraries again).
add_test(NAME Package.DebianPackageHoldsAndRuns COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/package.sh)
# COST: started first, so that its compile overlaps the other tests instead of running alone at the end.
set_tests_properties(Package.DebianPackageHoldsAndRuns PROPERTIES LABELS "sumo;slow" ENVIRONMENT "${FT_TEST_ENV}"
                     PASS_REGULAR_EXPRESSION "package ok: " TIMEOUT 1800 COST 10000)
