cmake_minimum_required(VERSION 3.25)
project(sensornoise VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every static library also goes into the Python module (python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(SN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SN_BUILD_TESTS "Build the test suite" ON)
option(SN_BUILD_BENCH "Build the benchmarks" ON)
option(SN_MPI "Build the MPI fleet runner (Open MPI: libopenmpi-dev, openmpi-bin)" OFF)
option(SN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings as an INTERFACE target: applied to our code only, never to third-party headers.
add_library(sn_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports a false -Wrestrict on std::string concatenation at -O2/-O3
# (GCC bug 105329); every other warning stays an error.
target_compile_options(sn_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(SN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Eigen chooses its aligned allocator by __SANITIZE_ADDRESS__: our instrumented code
  # would free with the hand-made aligned free what Ceres' uninstrumented shared
  # library allocated with plain malloc (or the reverse), an ODR mismatch ASan reports
  # as a heap-buffer-overflow. glibc malloc is 16-byte aligned, all Eigen needs here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR CMAKE_CXX_COMPILER_VERSION VERSION_LESS 16)
    message(FATAL_ERROR "SN_FUZZ needs clang >= 16 (CC=clang-16 CXX=clang++-16); scripts/fuzz.sh configures it")
  endif()
  # Coverage for libFuzzer on every object; libFuzzer's main only in the fuzz targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined -g)
  # libstdc++ 12 offers <expected> only when __cpp_concepts >= 202002L; clang 16 has
  # what it uses (P0848, conditionally trivial special members) but still says 201907L.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-U__cpp_concepts> $<$<COMPILE_LANGUAGE:CXX>:-D__cpp_concepts=202002L>)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)  # as for SN_SANITIZE
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# In layer order, each folder using only those above it (docs/architecture.md;
# tests/architecture checks the include directions).
add_subdirectory(lib)
add_subdirectory(lib/kalman)
add_subdirectory(lib/bag)
add_subdirectory(analyzers)
add_subdirectory(fitters)
add_subdirectory(exports)
add_subdirectory(workbench/result)
add_subdirectory(workbench/report)
add_subdirectory(workbench)
add_subdirectory(workbench/fleet)
add_subdirectory(cli)
add_subdirectory(python)
if(SN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(SN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(SN_BUILD_BENCH AND NOT SN_SANITIZE)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
