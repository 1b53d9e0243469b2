cmake_minimum_required(VERSION 3.22)
project(holorecon LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HOLORECON_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HOLORECON_BUILD_BENCH "Build the Google Benchmark target" ON)

option(HOLORECON_SANITIZE "Build everything with AddressSanitizer and UBSan (scripts/sanitize.sh)" OFF)
option(HOLORECON_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang; scripts/fuzz.sh)" OFF)

# Warnings apply to our targets only (library headers are included as SYSTEM).
set(HOLORECON_WARNINGS -Wall -Wextra)

if(HOLORECON_SANITIZE OR HOLORECON_FUZZ)
  # Every error is fatal, so that a report fails the test that caused it
  # (vptr stays recoverable for tests/sanitizer/ubsan.supp; see also
  # core/CMakeLists.txt on CGAL's arrangement).
  # -U__SANITIZE_ADDRESS__: GCC defines it under ASan and Eigen then stops
  # trusting malloc's alignment, allocating blocks that Debian's
  # uninstrumented PCL frees with free() (a false "bad free" in ConcaveHull).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fsanitize-recover=vptr -fno-omit-frame-pointer -U__SANITIZE_ADDRESS__)
  add_link_options(-fsanitize=address,undefined)
  if(HOLORECON_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

# Third-party libraries. PCL and CGAL headers stay inside core/*.cpp files.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Debian's VTK config (pulled in by PCL's io) names MPI::MPI_C in the link
# interface of its VTK::mpi module, which nothing here links. Without an MPI
# development package that target is missing and configuring fails, so an
# empty stand-in is declared instead of installing MPI.
find_package(MPI COMPONENTS C QUIET)
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(PCL 1.10 REQUIRED COMPONENTS common io filters features kdtree search sample_consensus segmentation surface)
find_package(CGAL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(HOLORECON_FUZZ)
  # The fuzz build (clang, scripts/fuzz.sh): the readers and their harnesses only.
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

# The program embeds its shaders; see shaders/CMakeLists.txt.
add_subdirectory(core)
add_subdirectory(panels)
add_subdirectory(viewer)

if(HOLORECON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

