cmake_minimum_required(VERSION 3.20)
project(carry VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Decentralized collective transport sandbox")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The libraries go into the drawing module (a shared object) as well as the executable;
# without semantic interposition their calls still inline across files as before.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(CARRY_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(CARRY_BUILD_BENCHMARKS "Build the benchmark executables" ${PROJECT_IS_TOP_LEVEL})
option(CARRY_SANITIZE "Build with address and undefined-behaviour sanitizers (and float-cast-overflow)" OFF)
option(CARRY_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(CARRY_PYTHON "Build the Python package (pybind11) when pybind11 is found" ON)

# Link-time optimization lets the per-robot controller calls inline across files.
include(CheckIPOSupported)
check_ipo_supported(RESULT carry_ipo_ok OUTPUT carry_ipo_msg LANGUAGES CXX)
if(carry_ipo_ok AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug" AND NOT CARRY_SANITIZE AND NOT CARRY_FUZZ)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()

# float-cast-overflow is not part of GCC's "undefined"; no recovery, so a finding fails the test.
set(carry_sanitizers address,undefined,float-cast-overflow)
if(CARRY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CARRY_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DCARRY_FUZZ=ON ...")
  endif()
  set(CARRY_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CARRY_SANITIZE)
  # Line tables are all a finding's stack needs; full debug info (Debug only) takes a
  # third longer to compile.
  add_compile_options(-fsanitize=${carry_sanitizers} -fno-sanitize-recover=all -fno-omit-frame-pointer
                      $<IF:$<CONFIG:Debug>,-g,-g1>)
  add_link_options(-fsanitize=${carry_sanitizers})
endif()

if(PROJECT_IS_TOP_LEVEL)
  add_compile_options(-Wall -Wextra -Wpedantic)
endif()
add_compile_options(-fno-semantic-interposition)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Python: Debian's interpreter, which sees Debian's numpy and pandas. Not in sanitizer builds:
# an instrumented module cannot be loaded into an uninstrumented python3.
set(CARRY_BUILD_PYTHON OFF)
if(CARRY_PYTHON AND NOT CARRY_SANITIZE)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(CARRY_BUILD_PYTHON ON)
  else()
    message(STATUS "carry: no Python package (needs pybind11-dev and python3-dev: ./install.sh installs them)")
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/CarryLibrary.cmake)

# The folders are the architecture (docs/architecture.md); one library each.
add_subdirectory(agents)
add_subdirectory(obstacles)
add_subdirectory(planning)
add_subdirectory(video)
add_subdirectory(sandbox)

# The installed package: find_package(carry COMPONENTS core video) (examples/ builds
# against it); each component its own export, so that core never asks for OpenCV.
carry_umbrella_headers()
install(EXPORT carry_core_targets NAMESPACE carry:: FILE carryCoreTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/carry COMPONENT core)
install(EXPORT carry_video_targets NAMESPACE carry:: FILE carryVideoTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/carry COMPONENT video)
configure_package_config_file(cmake/carryConfig.cmake.in ${PROJECT_BINARY_DIR}/carryConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/carry)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/carryConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/carryConfig.cmake ${PROJECT_BINARY_DIR}/carryConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/carry)

if(CARRY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CARRY_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(CARRY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
