# libFuzzer harnesses (FRENETTRACK_FUZZ=ON, clang): one per input format; scripts/fuzz.sh runs them.
add_library(ft_fuzz_util STATIC fuzz_util.cpp)
target_include_directories(ft_fuzz_util PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ft_fuzz_util PRIVATE FT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_custom_target(fuzzers)
foreach(name scenario train_config checkpoint recording frenet_csv)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ft_fuzz_util ft_app)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  ft_target_defaults(fuzz_${name})
  add_dependencies(fuzzers fuzz_${name})
endforeach()
