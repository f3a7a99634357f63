cmake_minimum_required(VERSION 3.25)
project(vigil VERSION 0.1.0 LANGUAGES CXX)

# vigil: inspection planning with mobile robots (Faigl, Kulich, Preucil 2011).
# One library per pipeline stage; include paths follow the tree from the repository root.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(VIGIL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(VIGIL_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on everything built here (scripts/sanitize).
option(VIGIL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets under tests/fuzz (clang only; scripts/fuzz). Implies the sanitizers.
option(VIGIL_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)

include(cmake/Dependencies.cmake)

add_compile_options(-Wall -Wextra)
if(VIGIL_SANITIZE OR VIGIL_BUILD_FUZZERS)
  # Any UB report aborts (no recovery), so that a test or a fuzz run fails on it.
  set(VIGIL_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${VIGIL_SANITIZER_FLAGS})
  add_link_options(${VIGIL_SANITIZER_FLAGS})
endif()
if(VIGIL_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback for libFuzzer in every library
endif()
if(VIGIL_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VIGIL_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_subdirectory(tsp)
add_subdirectory(geometry)
add_subdirectory(distance)
add_subdirectory(planners)
add_subdirectory(experiments/external)
add_subdirectory(experiments/pipeline)
add_subdirectory(experiments/record)
add_subdirectory(experiments/tables)
add_subdirectory(experiments/draw)
add_subdirectory(experiments/report)
add_subdirectory(experiments/trend)
add_subdirectory(experiments/disturbance)
add_subdirectory(experiments/sweep)
add_subdirectory(cli)

if(VIGIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VIGIL_BUILD_BENCHMARKS)
  add_subdirectory(experiments/bench)
endif()
if(VIGIL_BUILD_TESTS OR VIGIL_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)  # the fuzz entry points; the libFuzzer executables only with VIGIL_BUILD_FUZZERS
endif()
