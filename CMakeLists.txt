cmake_minimum_required(VERSION 3.16)
project(railsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Debian's Simbody 3.7 is built without NDEBUG and its StateImpl.h changes layout when NDEBUG is
# defined: code that includes Simbody headers must never see -DNDEBUG. The default build type is an
# optimised one without it, and NDEBUG is stripped from the standard configurations too.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Optimized CACHE STRING "Optimized (-O2 -g, no NDEBUG), Debug, ..." FORCE)
endif()
set(CMAKE_CXX_FLAGS_OPTIMIZED "-O2 -g" CACHE STRING "" FORCE)
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()

# A switch on an enum that leaves a case out is an error: a new element kind, channel or plane
# must be handled wherever one is dispatched on (issue 20), never fall into another's branch.
add_compile_options(-Wall -Wextra -Werror=switch)

# AddressSanitizer and UndefinedBehaviorSanitizer on all of our code (cmake -DRAILSIM_SANITIZE=ON);
# .ci/run builds this into build-sanitize and runs the fast tests under it (docs/reliability.md).
option(RAILSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(RAILSIM_SANITIZE)
  # -O1 -g1 (line tables for the reports) builds in about half the time of -O2 -g.
  set(CMAKE_CXX_FLAGS_OPTIMIZED "-O1 -g1" CACHE STRING "" FORCE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer (cmake -DRAILSIM_FUZZ=ON with CXX=clang++): only the fuzz targets of tests/fuzz and the
# libraries they test are configured; ./setup.sh fuzz builds them into build-fuzz and runs them.
option(RAILSIM_FUZZ "Build the libFuzzer targets (clang) instead of the project" OFF)
if(RAILSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RAILSIM_FUZZ needs clang: configure with CXX=clang++")
  endif()
  set(CMAKE_CXX_FLAGS_OPTIMIZED "-O1 -g" CACHE STRING "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(console_bridge REQUIRED)
find_package(Simbody REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)
# Optional: sweeps over MPI ranks (README). -DRAILSIM_MPI=OFF builds without it even when found.
option(RAILSIM_MPI "Build railsim sweep with MPI when OpenMPI is found" ON)
set(RAILSIM_WITH_MPI OFF)
if(RAILSIM_MPI AND NOT RAILSIM_FUZZ)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(RAILSIM_WITH_MPI ON)
  endif()
endif()
message(STATUS "railsim sweep over MPI: ${RAILSIM_WITH_MPI}")

enable_testing()

add_subdirectory(src)
add_subdirectory(plugins)
if(RAILSIM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(tests)
add_subdirectory(examples)
add_subdirectory(benchmarks)
