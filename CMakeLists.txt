cmake_minimum_required(VERSION 3.22)  # gtest_discover_tests TEST_FILTER
project(trainbridge VERSION 0.2.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's Simbody is built without NDEBUG, and its inline State code has
# extra members without it: defining NDEBUG here breaks the ABI (a crash in
# realizeTopology). Keep NDEBUG off.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(TRAINBRIDGE_WERROR "Treat compiler warnings as errors" OFF)
option(TRAINBRIDGE_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TRAINBRIDGE_TESTS "Build the tests" ON)
option(TRAINBRIDGE_FUZZ "Build the libFuzzer harnesses (clang; tools/fuzz)" OFF)
# EIGEN_NO_DEBUG keeps Eigen fast outside Debug, but not under the sanitizers:
# there Eigen's size and index assertions catch a wrong size before it writes
# out of bounds.
if(NOT TRAINBRIDGE_SANITIZE)
  add_compile_definitions($<$<NOT:$<CONFIG:Debug>>:EIGEN_NO_DEBUG>)
endif()

# Every dependency is a Debian package (tools/setup installs them).
find_package(Simbody REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymGEigsShiftSolver.h REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
# Campaigns over MPI ranks (Debian's Open MPI): on when it is found.
find_package(MPI QUIET COMPONENTS CXX)
option(TRAINBRIDGE_MPI "Spread campaigns over MPI ranks (Open MPI)" ${MPI_CXX_FOUND})
if(TRAINBRIDGE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# The Python module (pybind11): on when pybind11 is found. It is built for
# Debian's interpreter, whose numpy, pytest and VTK are the packages
# tools/setup installs; another python3 on PATH (pyenv, a venv) lacks them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
option(TRAINBRIDGE_PYTHON "Build the Python module (pybind11)" ${pybind11_FOUND})
if(TRAINBRIDGE_PYTHON)
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  # The static libraries become part of a shared module.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_library(trainbridge_warnings INTERFACE)
target_compile_options(trainbridge_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  $<$<BOOL:${TRAINBRIDGE_WERROR}>:-Werror>)
if(TRAINBRIDGE_SANITIZE)
  target_compile_options(trainbridge_warnings INTERFACE -fsanitize=address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(trainbridge_warnings INTERFACE -fsanitize=address,undefined)
endif()
# The fuzz build: every object instrumented for libFuzzer's coverage and
# checked by both sanitizers.
if(TRAINBRIDGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRAINBRIDGE_FUZZ needs clang (tools/fuzz sets CXX=clang++)")
  endif()
  target_compile_options(trainbridge_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(trainbridge_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)
if(TRAINBRIDGE_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(TRAINBRIDGE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
