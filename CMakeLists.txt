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

include(cmake/Dependencies.cmake)

add_compile_options(-Wall -Wextra)
if(VIGIL_SANITIZE)
  # Any UB report aborts (no recovery), so that a test fails on it.
  set(VIGIL_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${VIGIL_SANITIZER_FLAGS})
  add_link_options(${VIGIL_SANITIZER_FLAGS})
endif()

add_subdirectory(tsp)
add_subdirectory(geometry)
add_subdirectory(distance)
add_subdirectory(planners)
add_subdirectory(experiments/pipeline)
add_subdirectory(experiments/tables)
add_subdirectory(experiments/draw)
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
