# The Python module `frenettrack` for the system /usr/bin/python3: the C++ extension frenettrack._core
# and the package around it, both put into build/python/frenettrack (PYTHONPATH=build/python).
# Python and pybind11 are found by the top CMakeLists.txt (the module is optional).

set(FT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation (GCC runs it serially; the time goes into the C++ libraries anyway).
pybind11_add_module(ft_python MODULE NO_EXTRAS module.cpp types.cpp reference.cpp controllers.cpp env.cpp env_util.cpp
                    fleet_env.cpp)
set_target_properties(ft_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${FT_PYTHON_DIR}/frenettrack)
target_include_directories(ft_python PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ft_python PRIVATE ft_scenario ft_sumo ft_geometry ft_tracking ft_vehicle ft_policy ft_control ft_common)
ft_target_defaults(ft_python)

# The pure-Python part, copied beside the extension (re-copied when a file changes).
file(GLOB _py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/frenettrack/*.py)
foreach(_src IN LISTS _py_sources)
  get_filename_component(_name ${_src} NAME)
  configure_file(${_src} ${FT_PYTHON_DIR}/frenettrack/${_name} COPYONLY)
endforeach()

# `cmake --install` puts the package where Debian's Python looks under the prefix (/usr for the .deb);
# under another prefix P, add P/lib/python3/dist-packages to PYTHONPATH. Under `pip install .`
# (scikit-build-core) the prefix is the wheel's site-packages.
if(SKBUILD)
  set(FT_PYTHON_SITE ".")
endif()
set(FT_PYTHON_SITE "lib/python3/dist-packages" CACHE STRING "Install folder of the Python package, under the prefix")
install(TARGETS ft_python LIBRARY DESTINATION ${FT_PYTHON_SITE}/frenettrack)
install(FILES ${_py_sources} DESTINATION ${FT_PYTHON_SITE}/frenettrack)
