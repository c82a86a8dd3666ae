# The Python module `roadtest` (docs/python.md): roadtest.Vessel (the vessel
# SDK's callbacks) and roadtest.evaluate (the `roadtest evaluate --json`
# records), built with pybind11 for the system python3 (Debian pybind11-dev,
# python3-dev). Target roadtest_python -> build/lib/roadtest.cpython-*.so.
#
# Not built when ROADTEST_SANITIZE or ROADTEST_FUZZ is set: a module
# instrumented with ASan cannot be loaded by an uninstrumented python3.
# Installed (component python) into ROADTEST_PYTHON_DIR under the prefix:
# lib/python3.X/dist-packages on Debian, on the system python3's path for
# the prefixes /usr/local (the default) and /usr.

if(ROADTEST_SANITIZE OR ROADTEST_FUZZ)
  message(STATUS "roadtest_python: not built (a sanitized module cannot load in python3)")
  return()
endif()
# The system interpreter, not one a version manager put first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "roadtest_python: not built (needs python3-dev and pybind11-dev: "
                 "scripts/install-deps)")
  return()
endif()

pybind11_add_module(roadtest_python module.cc vessel.cc evaluate.cc bindings.h)
set_target_properties(roadtest_python PROPERTIES OUTPUT_NAME roadtest
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
target_compile_options(roadtest_python PRIVATE ${ROADTEST_WARNINGS})
target_include_directories(roadtest_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(roadtest_python PRIVATE ROADTEST_VERSION="${PROJECT_VERSION}")
target_link_libraries(roadtest_python PRIVATE roadtest::vessel_sdk roadtest::evaluate_command)

# lib/, not CMAKE_INSTALL_LIBDIR: python3 looks in PREFIX/lib/python3.X whatever the
# multiarch library folder (lib/x86_64-linux-gnu for the prefix /usr on Debian).
get_filename_component(_rt_site_dir "${Python3_SITEARCH}" NAME)  # dist-packages on Debian
set(ROADTEST_PYTHON_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_rt_site_dir}"
  CACHE STRING "Where the Python module is installed, relative to the prefix")
install(TARGETS roadtest_python LIBRARY DESTINATION ${ROADTEST_PYTHON_DIR} COMPONENT python)
# roadtest_dask (docs/distributed.md): pure Python on top of the module, beside it in the build
# tree (copied again whenever it changes) and in the prefix.
configure_file(roadtest_dask.py ${PROJECT_BINARY_DIR}/lib/roadtest_dask.py COPYONLY)
install(FILES roadtest_dask.py DESTINATION ${ROADTEST_PYTHON_DIR} COMPONENT python)
# For tests/CMakeLists.txt: the interpreter the module is built for.
set(ROADTEST_PYTHON3 ${Python3_EXECUTABLE} PARENT_SCOPE)
