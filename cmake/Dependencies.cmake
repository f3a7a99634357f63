# Every external dependency of vigil, each a Debian package installed by scripts/setup.
find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options graph)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
# Clipper 6 (libpolyclipping-dev): integer polygon clipping behind geometry/region (see README).
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
# Cairo (libcairo2-dev): SVG, PNG and PDF figures of experiments/draw (vigil draw, vigil tables).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
if(VIGIL_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VIGIL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
