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
# libFuzzer harnesses (tests/fuzz/): needs clang; every library gets coverage instrumentation for them.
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
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(NOT Python_Development.Module_FOUND OR NOT pybind11_FOUND)
    message(STATUS "pybind11 or the Python headers not found (pybind11-dev python3-dev): the Python module is not built")
    set(FRENETTRACK_PYTHON OFF)
  endif()
endif()
if(FRENETTRACK_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# One compile per few sources: a build from scratch (the README's commands, CI, the package) takes about
# a quarter less time. OFF for quicker rebuilds of a single file while developing.
option(FRENETTRACK_UNITY "Unity build (several sources per compile)" ON)
set(CMAKE_UNITY_BUILD ${FRENETTRACK_UNITY})

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Which SUMO: Debian's (/usr/share/sumo/cmake) by default, or another one's SUMOConfig.cmake named by
# SUMO_DIR (scripts/setup.sh --sumo pip passes the eclipse-sumo wheel's, in .venv/).
find_package(SUMO REQUIRED)
find_package(PROJ CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Optional: what `run` does not need. Each missing one is said once at configure time.
# Open MPI: parallel `train` under mpirun; without it train runs as one process.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  set(FRENETTRACK_WITH_MPI ON)
else()
  set(FRENETTRACK_WITH_MPI OFF)
  message(STATUS "Open MPI not found (libopenmpi-dev): train runs as one process; mpirun use is refused with the reason")
endif()
# GoogleTest: the tests only.
option(FRENETTRACK_TESTS "Build the test suite (needs GoogleTest)" ON)
if(FRENETTRACK_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(STATUS "GoogleTest not found (libgtest-dev libgmock-dev): the tests are not built (bash scripts/setup.sh test installs it)")
    set(FRENETTRACK_TESTS OFF)
  endif()
endif()

# The SUMO we build against: its version (for `frenettrack --version` and the API it offers, see
# plugin/sumo/sumo_build.h.in), its SUMO_HOME and the folder of its binaries (sumo, sumo-gui, netconvert),
# all taken from the SUMO that find_package found, so a build never mixes two SUMOs.
get_filename_component(FT_SUMO_PREFIX "${SUMO_DIR}/.." ABSOLUTE)
# Both layouts have bin/, data/ and tools/ beside cmake/: the wheel's sumo/ folder, and Debian's
# /usr/share/sumo (whose bin/ links to /usr/bin).
set(FRENETTRACK_SUMO_BIN_DIR "${FT_SUMO_PREFIX}/bin")
set(FRENETTRACK_SUMO_HOME "${FT_SUMO_PREFIX}")
set(FRENETTRACK_SUMO_VERSION "unknown")
execute_process(COMMAND "${FRENETTRACK_SUMO_BIN_DIR}/sumo" --version OUTPUT_VARIABLE _sumo_version_text ERROR_QUIET)
if(_sumo_version_text MATCHES "sumo (Version )?([0-9]+)\\.([0-9]+)\\.([0-9]+)")
  set(FRENETTRACK_SUMO_VERSION "${CMAKE_MATCH_2}.${CMAKE_MATCH_3}.${CMAKE_MATCH_4}")
  set(FRENETTRACK_SUMO_VERSION_MAJOR ${CMAKE_MATCH_2})
  set(FRENETTRACK_SUMO_VERSION_MINOR ${CMAKE_MATCH_3})
else()
  message(FATAL_ERROR "could not read the version of ${FRENETTRACK_SUMO_BIN_DIR}/sumo (SUMO_DIR=${SUMO_DIR})")
endif()
get_target_property(FT_SUMO_INCLUDE_DIR SUMO::libsumocpp INTERFACE_INCLUDE_DIRECTORIES)
if(NOT EXISTS "${FT_SUMO_INCLUDE_DIR}/libsumo/libsumo.h")
  set(FT_SUMO_INCLUDE_DIR /usr/include)  # Debian's config names a folder it does not ship; the headers are here
endif()
# PROJ: SUMO links one, and two PROJs in one process share C++ symbol names (a PROJ 6 object destroyed by
# PROJ 9's destructor crashes at exit). So the SUMO session uses the PROJ that SUMO itself loads: Debian's
# for Debian's SUMO, the wheel's bundled copy (PROJ 6.3, called through the same C API, with Debian's
# proj.h) for eclipse-sumo, with that copy's data (PROJ_DATA, see plugin/sumo/sumo_process.cpp).
get_filename_component(_ft_wheel_libs "${FT_SUMO_PREFIX}/../eclipse_sumo.libs" ABSOLUTE)
file(GLOB FT_SUMO_BUNDLED_PROJ "${_ft_wheel_libs}/libproj-*.so*")
if(FT_SUMO_BUNDLED_PROJ)
  list(GET FT_SUMO_BUNDLED_PROJ 0 FT_SUMO_PROJ)  # linked by path (plugin/CMakeLists.txt)
  set(FT_SUMO_PROJ_DATA "${FRENETTRACK_SUMO_HOME}/data/proj")
else()
  set(FT_SUMO_PROJ PROJ::proj)
  set(FT_SUMO_PROJ_DATA "")
endif()
if(FT_SUMO_BUNDLED_PROJ)
  # The wheel's libsumocpp lives outside the loader's paths: installed binaries and the Python module keep
  # the path to it (and to the wheel's own libraries beside it).
  set(CMAKE_INSTALL_RPATH "${FT_SUMO_PREFIX}/lib64;${_ft_wheel_libs}")
endif()
message(STATUS "SUMO ${FRENETTRACK_SUMO_VERSION}: headers ${FT_SUMO_INCLUDE_DIR}, binaries ${FRENETTRACK_SUMO_BIN_DIR}, SUMO_HOME ${FRENETTRACK_SUMO_HOME}")

# Pure code (geometry, vehicle models, policy/) must not see SUMO or PROJ: its include path starts with
# shadow headers that stop the compile with a message, so a stray include fails at build time.
set(FT_GUARD_DIR "${CMAKE_BINARY_DIR}/pure_guard")
file(GLOB _sumo_headers RELATIVE "${FT_SUMO_INCLUDE_DIR}" "${FT_SUMO_INCLUDE_DIR}/libsumo/*.h")
foreach(_h IN LISTS _sumo_headers ITEMS proj.h proj/coordinateoperation.hpp)
  file(WRITE "${FT_GUARD_DIR}/${_h}"
       "#error \"${_h}: pure FrenetTrack code (plugin/geometry, plugin/vehicle, policy/) may not include SUMO or PROJ\"\n")
endforeach()
# Applied PRIVATE to each pure target, so it guards that target's own sources and not its users'.
function(ft_pure_target target)
  target_include_directories(${target} BEFORE PRIVATE "${FT_GUARD_DIR}")
endfunction()

# policy/ is the layer below plugin/: its include path also starts with a shadow of every plugin/ header.
set(FT_POLICY_GUARD_DIR "${CMAKE_BINARY_DIR}/policy_guard")
file(GLOB_RECURSE _plugin_headers RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plugin/*.h)
foreach(_h IN LISTS _plugin_headers)
  file(CONFIGURE OUTPUT "${FT_POLICY_GUARD_DIR}/${_h}"
       CONTENT "#error \"${_h}: policy/ code may not include plugin/ headers (policy is the layer below plugin)\"\n")
endforeach()
function(ft_policy_target target)
  target_include_directories(${target} BEFORE PRIVATE "${FT_POLICY_GUARD_DIR}")
endfunction()

# common/ is the ground floor: its include path starts with a shadow of every other header of ours.
set(FT_COMMON_GUARD_DIR "${CMAKE_BINARY_DIR}/common_guard")
file(GLOB_RECURSE _upper_headers RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/plugin/*.h
     ${PROJECT_SOURCE_DIR}/policy/*.h)
foreach(_h IN LISTS _upper_headers)
  file(CONFIGURE OUTPUT "${FT_COMMON_GUARD_DIR}/${_h}"
       CONTENT "#error \"${_h}: common/ code may include only common/ headers (it is the ground floor)\"\n")
endforeach()
function(ft_common_target target)
  target_include_directories(${target} BEFORE PRIVATE "${FT_COMMON_GUARD_DIR}")
endfunction()

include(GNUInstallDirs)
# The installed layout: headers under include/frenettrack (included as "common/...", "policy/...", "plugin/..."), the
# bundled data under share/frenettrack, the CMake package under lib/cmake/FrenetTrack.
set(FT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/frenettrack)
set(FT_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/frenettrack)
# A library of the package: its headers from the source tree when building, from the install when used,
# exported as FrenetTrack::<name>.
function(ft_library target name)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${FT_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY FT_EXPORTED_TARGETS ${target})
endfunction()

# Warnings for our own targets only; dependencies come in as system headers.
function(ft_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()

add_subdirectory(common)
add_subdirectory(policy)
add_subdirectory(plugin)
if(FRENETTRACK_PYTHON)
  add_subdirectory(python)
endif()

# The link graph, for the layering check (tests/layering/check_layers.py): target, folder, sources, links.
get_property(_ft_exported GLOBAL PROPERTY FT_EXPORTED_TARGETS)
set(_ft_layers "")
set(_ft_layer_targets ${_ft_exported})
if(FRENETTRACK_PYTHON)
  list(APPEND _ft_layer_targets ft_python)
endif()
foreach(_t IN LISTS _ft_layer_targets ITEMS frenettrack)
  set(_n ${_t})
  if(_t STREQUAL "frenettrack")
    set(_n "exe:frenettrack")
  endif()
  string(APPEND _ft_layers "${_n}\t$<TARGET_PROPERTY:${_t},SOURCE_DIR>\t$<JOIN:$<TARGET_PROPERTY:${_t},SOURCES>,;>\t$<JOIN:$<TARGET_PROPERTY:${_t},LINK_LIBRARIES>,;>\n")
endforeach()
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/layers.tsv CONTENT "${_ft_layers}")

# Install: the binary, the libraries and their headers, the bundled data and a CMake package
# (find_package(FrenetTrack CONFIG) -> FrenetTrack::common, ::control, ::controllers, ::learning, ::policy,
# ::geometry, ::vehicle, ::tracking, ::sumo, ::cosim, ::parallel, ::isolation, ::training, ::evaluation, ::app).
get_property(_ft_exported GLOBAL PROPERTY FT_EXPORTED_TARGETS)
if(SKBUILD)
  # `pip install .` (pyproject.toml): the Python package (python/CMakeLists.txt), the command into the
  # environment's bin/ and the data into its share/frenettrack, where the command looks beside itself and
  # the package looks under sys.prefix. No libraries, headers or CMake package: that is `cmake --install`.
  install(TARGETS frenettrack RUNTIME DESTINATION ${SKBUILD_SCRIPTS_DIR})
  install(DIRECTORY policy/models DESTINATION ${SKBUILD_DATA_DIR}/share/frenettrack/policy)
  install(DIRECTORY networks scenarios DESTINATION ${SKBUILD_DATA_DIR}/share/frenettrack PATTERN "__pycache__" EXCLUDE)
  install(DIRECTORY scripts/bench DESTINATION ${SKBUILD_DATA_DIR}/share/frenettrack/scripts PATTERN "__pycache__" EXCLUDE)
  return()
endif()
install(TARGETS frenettrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${_ft_exported} EXPORT FrenetTrackTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY common policy plugin DESTINATION ${FT_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/generated/common/version.h DESTINATION ${FT_INSTALL_INCLUDEDIR}/common)
install(DIRECTORY policy/models DESTINATION ${FT_INSTALL_DATADIR}/policy)
install(DIRECTORY networks scenarios DESTINATION ${FT_INSTALL_DATADIR} PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY scripts/bench DESTINATION ${FT_INSTALL_DATADIR}/scripts PATTERN "__pycache__" EXCLUDE)
set(FT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FrenetTrack)
install(EXPORT FrenetTrackTargets NAMESPACE FrenetTrack:: DESTINATION ${FT_CMAKE_DIR})
include(CMakePackageConfigHelpers)
file(WRITE ${PROJECT_BINARY_DIR}/FrenetTrackConfig.cmake.in [=[
@PACKAGE_INIT@
# The bundled scenarios, networks and policies (before the dependencies' configs reset PACKAGE_PREFIX_DIR).
set_and_check(FrenetTrack_DATA_DIR "@PACKAGE_FT_INSTALL_DATADIR@")
# FrenetTrack's libraries link these (statically built, so their users link them too).
include(CMakeFindDependencyMacro)
find_dependency(Threads)
find_dependency(Eigen3 3.3 NO_MODULE)
# The SUMO these libraries were built against (Debian's, or the eclipse-sumo wheel's): another release's
# libsumocpp has another ABI.
if(NOT SUMO_DIR)
  set(SUMO_DIR "@SUMO_DIR@")
endif()
find_dependency(SUMO)
find_dependency(PROJ CONFIG)
find_dependency(yaml-cpp)
find_dependency(pugixml)
find_dependency(CLI11 CONFIG)
find_dependency(nlohmann_json 3)
@FT_FIND_MPI@
include("${CMAKE_CURRENT_LIST_DIR}/FrenetTrackTargets.cmake")
check_required_components(FrenetTrack)
]=])
if(FRENETTRACK_WITH_MPI)
  set(FT_FIND_MPI "find_dependency(MPI COMPONENTS CXX)")
endif()
configure_package_config_file(${PROJECT_BINARY_DIR}/FrenetTrackConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/FrenetTrackConfig.cmake INSTALL_DESTINATION ${FT_CMAKE_DIR}
                              PATH_VARS FT_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FrenetTrackConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FrenetTrackConfig.cmake ${PROJECT_BINARY_DIR}/FrenetTrackConfigVersion.cmake
        DESTINATION ${FT_CMAKE_DIR})

# A Debian package (`cpack -G DEB` in a build folder; scripts/package.sh makes and checks it). It must be
# portable: a build with -march=native is refused.
set(CPACK_PACKAGE_NAME frenettrack)
set(CPACK_PACKAGE_VENDOR "FrenetTrack")
set(CPACK_PACKAGE_CONTACT "FrenetTrack developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SUMO co-simulation with Frenet references and learned path-tracking control")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the libraries the binary and the Python module link, by dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_DEPENDS "sumo (>= 1.15), python3 (>= 3.11), python3-numpy")
# Building against the headers and the CMake package needs what the libraries link.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libeigen3-dev, libproj-dev, libyaml-cpp-dev, libpugixml-dev, libcli11-dev, nlohmann-json3-dev, libopenmpi-dev")
if(FRENETTRACK_NATIVE)
  file(WRITE ${PROJECT_BINARY_DIR}/refuse_native_package.cmake
       "message(FATAL_ERROR \"this build uses -march=native, so its package would not run on other CPUs: configure a package build with -DFRENETTRACK_NATIVE=OFF (scripts/package.sh does)\")\n")
  set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_BINARY_DIR}/refuse_native_package.cmake)
endif()
include(CPack)

# What this build has of the optional parts (scripts/test.sh checks it before running the suite).
file(WRITE ${PROJECT_BINARY_DIR}/features.txt
     "tests ${FRENETTRACK_TESTS}\npython ${FRENETTRACK_PYTHON}\nmpi ${FRENETTRACK_WITH_MPI}\n")

if(FRENETTRACK_TESTS OR FRENETTRACK_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(FRENETTRACK_TESTS)
  add_subdirectory(tests)
endif()
