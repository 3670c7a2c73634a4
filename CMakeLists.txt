cmake_minimum_required(VERSION 3.22)
project(usvsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Headless 6-DOF unmanned surface vessel simulator")

option(USVSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(USVSIM_BUILD_BENCH "Build the Google Benchmark targets" OFF)
option(USVSIM_BUILD_RENDER "Build the OSMesa/EGL renderer" ON)
set(USVSIM_SANITIZE "" CACHE STRING "Comma-separated sanitizers, e.g. address,undefined")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/static)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(UsvsimOptions)     # usvsim::warnings, usvsim::sanitize, usvsim_add_library()
include(UsvsimDeps)        # third-party imported targets and the Bullet precision check
include(GNUInstallDirs)
include(UsvsimPython)      # USVSIM_BUILD_PYTHON: Debian's /usr/bin/python3 and pybind11 found

add_subdirectory(hydro)
add_subdirectory(controllers)
add_subdirectory(engine)
add_subdirectory(tools/wave_forces)  # mean-force breakdown of the wave-hull model (docs/WAVES.md)
if(USVSIM_BUILD_PYTHON)
  add_subdirectory(python)  # the `usvsim` Python package (docs/PYTHON.md)
endif()
if(USVSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(USVSIM_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
include(UsvsimInstall)
