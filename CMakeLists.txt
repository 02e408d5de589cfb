# offrisk — fast-time simulation and risk assessment of offshore offloading.
# Layout and dependency direction: README.md, "What is here" (one target per folder,
# dependencies one way: engine <- scenarios <- risk, db, reports <- tools).
cmake_minimum_required(VERSION 3.21)
project(offrisk VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Design and operational evaluation of offshore offloading")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OFFRISK_BUILD_TESTS "Build the doctest suite" ${PROJECT_IS_TOP_LEVEL})
option(OFFRISK_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(OFFRISK_WERROR "Treat compiler warnings as errors (CI)" OFF)
set(OFFRISK_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address;undefined")
option(OFFRISK_EIGEN_NAN_INIT "Initialise Eigen matrices with NaN to catch reads of unset values" OFF)
option(OFFRISK_FUZZ "Build the libFuzzer targets of the input readers (clang; fuzz/, the fuzz preset)" OFF)

# Dependencies: Debian 12 packages only (tools/setup-debian.sh installs them); Boost (Beast, Asio,
# header-only) is found in bridge/CMakeLists.txt, the only target that uses it.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
# libnetcdf (Capytaine's NetCDF databases, hydro/netcdf.hpp): Debian's libnetcdf-dev ships a
# pkg-config file; its CMake config pulls in HDF5's, which the pkg-config route does not need.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
# The TOML parser offrisk_scenarios uses: Debian's shared library, or, for fuzzing, toml++
# compiled header-only into the targets, so that libFuzzer sees (and is guided by) the
# coverage of the parser as well as of the readers.
set(OFFRISK_TOML_TARGET tomlplusplus::tomlplusplus)
if(OFFRISK_FUZZ)
  get_target_property(_offrisk_toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  add_library(offrisk_toml_header_only INTERFACE)
  target_include_directories(offrisk_toml_header_only SYSTEM INTERFACE ${_offrisk_toml_include})
  target_compile_definitions(offrisk_toml_header_only INTERFACE TOML_HEADER_ONLY=1)
  target_compile_features(offrisk_toml_header_only INTERFACE cxx_std_17)
  set(OFFRISK_TOML_TARGET offrisk_toml_header_only)
endif()
option(OFFRISK_WITH_MPI "Build offrisk run for MPI (OpenMPI) when MPI is found" ON)
if(OFFRISK_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(OFFRISK_BUILD_TESTS)
  find_package(doctest REQUIRED)
endif()
if(OFFRISK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# Warnings: an INTERFACE target linked PRIVATE so it never leaks to consumers.
add_library(offrisk_warnings INTERFACE)
add_library(offrisk::warnings ALIAS offrisk_warnings)
target_compile_options(offrisk_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${OFFRISK_WERROR}>:-Werror>)

if(OFFRISK_SANITIZE)
  string(REPLACE ";" "," _offrisk_san "${OFFRISK_SANITIZE}")
  add_compile_options(-fsanitize=${_offrisk_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_offrisk_san})
  # RelWithDebInfo's -g cut to line tables (-g1; clang reads it as -gline-tables-only): a
  # sanitizer's report still names the function, file and line of every frame, which is all
  # CI reads from it, while the compile costs about a quarter to a third less CPU and the
  # objects a quarter of the size (the CI presets asan, tsan and fuzz; .ci/run's budget).
  # A Debug sanitizer build keeps its full -g for a debugger.
  add_compile_options($<$<CONFIG:RelWithDebInfo>:-g1>)
endif()
if(OFFRISK_FUZZ)
  # coverage instrumentation for every library the fuzz targets link; the targets add
  # -fsanitize=fuzzer (libFuzzer's main) themselves
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(OFFRISK_EIGEN_NAN_INIT)
  add_compile_definitions(EIGEN_INITIALIZE_MATRICES_BY_NAN)
endif()

add_subdirectory(engine)
add_subdirectory(hydro)
add_subdirectory(offload)
add_subdirectory(scenarios)
add_subdirectory(risk)
add_subdirectory(reports)
add_subdirectory(db)
add_subdirectory(bridge)
add_subdirectory(tools)
if(OFFRISK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OFFRISK_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()
if(OFFRISK_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()
