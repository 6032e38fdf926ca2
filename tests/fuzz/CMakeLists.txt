# The fuzz targets (one per input format) are a library in every build with tests: regression_test.cpp replays the corpus and
# past findings through them. With FRENETTRACK_FUZZ=ON (clang) each also becomes a libFuzzer binary in
# build-*/fuzz/, which scripts/fuzz.sh runs.
add_library(ft_fuzz_targets STATIC fuzz_util.cpp targets.cpp)
target_include_directories(ft_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ft_fuzz_targets PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ft_fuzz_targets PUBLIC ft_app)
ft_target_defaults(ft_fuzz_targets)

if(FRENETTRACK_FUZZ)
  add_custom_target(fuzzers)
  foreach(name scenario train_config checkpoint recording frenet_csv)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ft_fuzz_targets)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    ft_target_defaults(fuzz_${name})
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
endif()
