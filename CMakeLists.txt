cmake_minimum_required(VERSION 3.25)
project(FrenetTrack VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Everything is built on the machine that runs it (the README's commands, CI), so the vector units it
# has can be used: AVX-512/AVX2/FMA make the networks' float products 3.5x faster than the SSE2 baseline
# (bench ddpg, hidden 64,64: 2,300 -> 8,400 updates/s on the development machine). Results stay
# deterministic for a given binary; they may differ in the last bits from a build without it.
option(FRENETTRACK_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
if(FRENETTRACK_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 warns spuriously about its own AVX-512 intrinsics once Eigen inlines them (maybe-uninitialized
  # in avx512fintrin.h); the warning says nothing about our code there.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# Sanitized builds stop at the first report (no recovery), so a test or fuzzer run cannot pass past one.
option(FRENETTRACK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(FRENETTRACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
# libFuzzer harnesses (fuzz/): needs clang; every library gets coverage instrumentation for them.
option(FRENETTRACK_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
if(FRENETTRACK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FRENETTRACK_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The Python module (python/) is a shared object that links the static libraries: they need PIC.
# Not in sanitized or fuzzing builds (an instrumented extension needs an instrumented interpreter).
option(FRENETTRACK_PYTHON "Build the Python module (pybind11)" ON)
if(FRENETTRACK_SANITIZE OR FRENETTRACK_FUZZ)
  set(FRENETTRACK_PYTHON OFF)
endif()
if(FRENETTRACK_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUMO REQUIRED)
find_package(PROJ CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)
include(GoogleTest)

# The SUMO version we build against, for `frenettrack --version`.
set(FRENETTRACK_SUMO_VERSION "unknown")
find_program(SUMO_BINARY sumo)
if(SUMO_BINARY)
  execute_process(COMMAND ${SUMO_BINARY} --version OUTPUT_VARIABLE _sumo_version_text ERROR_QUIET)
  if(_sumo_version_text MATCHES "Version ([0-9]+\\.[0-9]+\\.[0-9]+)")
    set(FRENETTRACK_SUMO_VERSION "${CMAKE_MATCH_1}")
  endif()
endif()
set(FRENETTRACK_SUMO_HOME "/usr/share/sumo" CACHE PATH "SUMO_HOME used when the environment has none")

# Pure code (geometry, vehicle models, policy/) must not see SUMO or PROJ: its include path starts with
# shadow headers that stop the compile with a message, so a stray include fails at build time.
set(FT_GUARD_DIR "${CMAKE_BINARY_DIR}/pure_guard")
file(GLOB _sumo_headers RELATIVE /usr/include /usr/include/libsumo/*.h)
foreach(_h IN LISTS _sumo_headers ITEMS proj.h proj/coordinateoperation.hpp)
  file(WRITE "${FT_GUARD_DIR}/${_h}"
       "#error \"${_h}: pure FrenetTrack code (plugin/geometry, plugin/vehicle, policy/) may not include SUMO or PROJ\"\n")
endforeach()
# Applied PRIVATE to each pure target, so it guards that target's own sources and not its users'.
function(ft_pure_target target)
  target_include_directories(${target} BEFORE PRIVATE "${FT_GUARD_DIR}")
endfunction()

# Warnings for our own targets only; dependencies come in as system headers.
function(ft_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()

add_subdirectory(policy)
add_subdirectory(plugin)
if(FRENETTRACK_PYTHON)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(fuzz)
add_subdirectory(tests)
