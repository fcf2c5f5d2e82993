cmake_minimum_required(VERSION 3.25)
project(semloc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code everywhere: the static libraries also go into the shared libsemloc
# and the Python module. Without semantic interposition the compiler may still inline and
# assume local binding as it does for the executable's default -fPIE.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEMLOC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SEMLOC_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SEMLOC_BUILD_PYTHON "Build the Python module (pybind11)" ON)
option(SEMLOC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# Precompiled headers (the standard library and Eigen) for every library target. ccache caches
# compiles that use them when told to overlook the PCH's timestamps and macros.
option(SEMLOC_PCH "Use precompiled headers" ON)
find_program(SEMLOC_CCACHE ccache)
if(SEMLOC_CCACHE)
  set(semloc_launcher "${SEMLOC_CCACHE}")
  if(SEMLOC_PCH)
    set(semloc_launcher ${CMAKE_COMMAND} -E env
        CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
        "${SEMLOC_CCACHE}")
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-fpch-preprocess)
    endif()
  endif()
  set(CMAKE_CXX_COMPILER_LAUNCHER ${semloc_launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${semloc_launcher})
endif()

# Gives a library target the project's precompiled header.
function(semloc_precompile target)
  if(SEMLOC_PCH)
    target_precompile_headers(${target} PRIVATE
      <algorithm> <cmath> <cstdint> <filesystem> <map> <memory> <optional> <sstream> <string>
      <vector> <Eigen/Core>)
  endif()
endfunction()

if(SEMLOC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12's flow-based warnings misread the sanitizers' instrumentation ("x" + std::string
  # gives -Warray-bounds in libstdc++'s memmove); the sanitizers check those accesses at run
  # time instead.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)
  endif()
endif()
option(SEMLOC_SANITIZE_THREAD "Build with ThreadSanitizer (not with SEMLOC_SANITIZE)" OFF)
if(SEMLOC_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  # The per-instruction-set clones are picked by ifunc resolvers, which the dynamic loader runs
  # before ThreadSanitizer's runtime is up (an instrumented resolver crashes): one baseline
  # version each instead (core/simd_clones.h, detection/internal/geometry.cpp).
  add_compile_definitions(SEMLOC_SIMD_CLONES= SEMLOC_NO_FMA_CLONES=)
endif()
# libFuzzer's coverage instrumentation everywhere; the fuzz targets link libFuzzer itself
# (fuzz/CMakeLists.txt, scripts/fuzz). Use with SEMLOC_SANITIZE.
option(SEMLOC_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(SEMLOC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEMLOC_FUZZ=ON needs clang (CXX=clang++); "
                        "CMAKE_CXX_COMPILER_ID is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
add_compile_options(-fno-semantic-interposition)
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d flann calib3d ximgproc)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Laser scans: PCL for PCD files, Embree for fast batched ray casts, Bullet for collision.
find_package(PCL REQUIRED COMPONENTS common io)
find_package(embree 3 REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)

# Shipped data (scenes, assets) is read from the source tree by tests and the CLI defaults.
set(SEMLOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(scenes)
add_subdirectory(sim)
add_subdirectory(detection)
add_subdirectory(recognition)
add_subdirectory(depth)
add_subdirectory(multimodal)
add_subdirectory(localization)
add_subdirectory(harness)
add_subdirectory(stress)
add_subdirectory(apps)
if(SEMLOC_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)

if(SEMLOC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
add_subdirectory(fuzz)

if(SEMLOC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
