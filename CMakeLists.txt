cmake_minimum_required(VERSION 3.25)
project(tsm-tune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TSM_SANITIZERS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TSM_WERROR "Treat warnings as errors" OFF)
option(BUILD_TESTING "Build the tests" ON)
option(TSM_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(TSM_WERROR)
  add_compile_options(-Werror)
endif()
if(TSM_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own aligned allocator; the uninstrumented
  # libraries (pagmo2's CMA-ES keeps Eigen members) still use malloc, and an
  # object allocated there and freed here would mismatch. Keep malloc (16-byte
  # aligned on x86-64 glibc and ASan alike).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED)
find_package(Ceres 2.1 REQUIRED)
find_package(Pagmo 2.18 REQUIRED)
find_package(orocos_kdl 1.4 REQUIRED)
find_package(KdlParser REQUIRED)  # cmake/FindKdlParser.cmake
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(MuJoCo 2.2 REQUIRED)  # cmake/FindMuJoCo.cmake

add_compile_definitions(TSM_VERSION="${PROJECT_VERSION}")

add_subdirectory(src)
add_subdirectory(tools)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TSM_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()
