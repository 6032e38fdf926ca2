# A project of its own built on an installed FrenetTrack: `cmake -S tests/downstream -B B
# -DCMAKE_PREFIX_PATH=<FrenetTrack's install prefix>`. It adds a controller and either drives an episode
# with it (`weave demo SCENARIO`) or hands its command line to FrenetTrack (`weave run ... --controller
# weave`, and every other subcommand).
cmake_minimum_required(VERSION 3.25)
project(WeaveController LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(FrenetTrack CONFIG REQUIRED)
add_executable(weave main.cpp)
target_link_libraries(weave PRIVATE FrenetTrack::app FrenetTrack::cosim)
