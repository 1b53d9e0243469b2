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

# Warnings apply to our targets only (library headers are included as SYSTEM).
set(HOLORECON_WARNINGS -Wall -Wextra)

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

# The program embeds its shaders; see shaders/CMakeLists.txt.
add_subdirectory(core)
add_subdirectory(panels)
add_subdirectory(viewer)

if(HOLORECON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
