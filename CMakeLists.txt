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
# Unity builds: each library's sources compiled in batches of 8 (the headers
# they share parsed once per batch, not once per file). Names in anonymous
# namespaces must then be unique within a library.
option(TSM_UNITY_BUILD "Compile each library's sources in batches (unity build)" ON)
option(TSM_PCH "Precompile the heavy third-party headers (JSON, Eigen, CLI11, GoogleTest)" ON)
# libFuzzer harnesses of the input readers (tests/fuzz/, README "Fuzzing"):
# clang only; everything is built with ASan + UBSan, and the readers also
# with coverage instrumentation, so that one build also runs the normal tests
# sanitized.
option(TSM_FUZZ "Build the libFuzzer harnesses (clang; implies the sanitizers' flags)" OFF)

# The Python module (python/): on when pybind11 is found. In a sanitizer
# build its tests preload the sanitizer runtime into the uninstrumented
# interpreter (python/CMakeLists.txt).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's python3-numpy, -pytest and -matplotlib belong to the system
  # interpreter, which may not be the first python3 on PATH.
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
include(CMakeDependentOption)
cmake_dependent_option(TSM_PYTHON "Build the Python module tsm_tune (pybind11)" ON "pybind11_FOUND" OFF)
if(TSM_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries go into the module
endif()

add_compile_options(-Wall -Wextra)
# With clang, link with lld where it is installed: the test build links about
# 150 executables against the static libraries, each in a third of GNU ld's
# time (0.47 s against 1.7 s for a sanitized test).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  get_filename_component(tsm_clang_dir ${CMAKE_CXX_COMPILER} REALPATH)
  get_filename_component(tsm_clang_dir ${tsm_clang_dir} DIRECTORY)
  find_program(TSM_LLD NAMES ld.lld HINTS ${tsm_clang_dir} NO_CACHE)
  if(TSM_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
if(TSM_WERROR)
  add_compile_options(-Werror)
endif()
if(TSM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TSM_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
if(TSM_SANITIZERS OR TSM_FUZZ)
  # -O1 (after the build type's flags, so it wins): what ASan recommends, and
  # instrumented code takes two to four times longer to compile at -O3.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan, Eigen switches to its own aligned allocator; the uninstrumented
  # libraries (pagmo2's CMA-ES keeps Eigen members) still use malloc, and an
  # object allocated there and freed here would mismatch. Keep malloc (16-byte
  # aligned on x86-64 glibc and ASan alike).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
# tsm_sanitized_at_O2(TARGET...): the simulation's and the tuner's inner
# loops (small fixed-size Eigen expressions) stay optimised in a sanitizer
# build; at -O1 they run several times slower, and the tests with them.
function(tsm_sanitized_at_O2)
  if(TSM_SANITIZERS OR TSM_FUZZ)
    foreach(target IN LISTS ARGN)
      target_compile_options(${target} PRIVATE -O2)
    endforeach()
  endif()
endfunction()
# tsm_fuzz_coverage(TARGET...): libFuzzer's coverage feedback (a counter on
# every edge, a hook on every comparison) in the readers the harnesses drive;
# elsewhere it would only slow the sanitized tests. Only the harnesses link
# libFuzzer (tests/fuzz/CMakeLists.txt); the other executables keep main().
function(tsm_fuzz_coverage)
  if(TSM_FUZZ)
    foreach(target IN LISTS ARGN)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
  endif()
endfunction()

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
find_package(tinyxml2 9 REQUIRED CONFIG)  # what urdfdom does not read of a URDF
find_package(MuJoCo 2.2 REQUIRED)  # cmake/FindMuJoCo.cmake
find_package(yaml-cpp 0.7 REQUIRED)  # export --format yaml
find_package(ZLIB REQUIRED)  # CRC-32 of the robustness checkpoint's records
find_package(Liquid REQUIRED)  # cmake/FindLiquid.cmake: Butterworth design of the log filter
find_package(Csv REQUIRED)  # cmake/FindCsv.cmake: robot logs

add_compile_definitions(TSM_VERSION="${PROJECT_VERSION}")

add_subdirectory(src)
add_subdirectory(tools)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TSM_PYTHON)
  add_subdirectory(python)  # after enable_testing(): it registers the pytest suite
endif()
if(TSM_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()
