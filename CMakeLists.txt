cmake_minimum_required(VERSION 3.16)
project(terraplan VERSION 0.1.0 LANGUAGES CXX)

# Options in the manif style: tests and benchmarks are optional, warnings are errors in
# our own targets only.
option(BUILD_TESTING "Build the GoogleTest suite" ON)
option(TERRAPLAN_BUILD_BENCH "Build the benchmark programs in bench/" ON)
option(TERRAPLAN_WERROR "Treat warnings as errors in terraplan's own targets" ON)
option(TERRAPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TERRAPLAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TerraplanDependencies)
include(TerraplanTarget)

if(TERRAPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer: every library is instrumented for coverage and built with ASan + UBSan; only the
# fuzz targets (tests/fuzz) link the fuzzer's main.
if(TERRAPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TERRAPLAN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(TERRAPLAN_SANITIZE)
    message(FATAL_ERROR "TERRAPLAN_FUZZ already builds with ASan + UBSan: leave TERRAPLAN_SANITIZE off")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Installed libraries and the program find ours through a RUNPATH relative to themselves (so
# the install works from any prefix), and OMPL, GDAL, OpenCV from the system.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# Arrows point one way: apps -> ompl_ext -> objectives -> state_spaces -> maps.
add_subdirectory(maps)
add_subdirectory(imagery)  # imagery -> maps: weighted road maps from images (terraplan weights)
add_subdirectory(state_spaces)
add_subdirectory(objectives)
add_subdirectory(ompl_ext)

# The umbrella target other OMPL programs link: terraplan::terraplan.
add_library(terraplan INTERFACE)
add_library(terraplan::terraplan ALIAS terraplan)
target_link_libraries(terraplan INTERFACE terraplan_maps terraplan_imagery terraplan_state_spaces
                      terraplan_objectives terraplan_ompl_ext)

add_subdirectory(apps)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)  # includes tests/fuzz (the corpus replay test, and the fuzz targets if TERRAPLAN_FUZZ)
elseif(TERRAPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TERRAPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(TerraplanInstall)
