cmake_minimum_required(VERSION 3.22)
project(dmo VERSION 0.1.0 LANGUAGES CXX DESCRIPTION "Discrete Mesh Optimization")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DMO_BUILD_TESTS "Build the test suite" ON)
option(DMO_BUILD_APPS "Build the dmo command-line tool" ON)
option(DMO_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(DMO_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(DMO_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(DMO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DMO_TSAN "Build with ThreadSanitizer (clang with LLVM's OpenMP; run with its Archer tool: scripts/tsan.sh)" OFF)
option(DMO_MIMALLOC "Link the dmo tool with mimalloc when found (faster set-up: fewer page faults)" ON)
option(DMO_NATIVE "Optimise for the build machine's CPU (-march=native: wider SIMD for the candidate batches)" OFF)
option(DMO_BUILD_PYTHON "Build the Python bindings when pybind11 is found (not with DMO_SANITIZE, DMO_TSAN or DMO_BUILD_FUZZ)" ON)

find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(dmo_warnings INTERFACE)
target_compile_options(dmo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict / -Warray-bounds positives inside libstdc++ (std::string
# concatenation, std::sort) and -Wmaybe-uninitialized inside Eigen's AVX-512 kernels at -O2
# and above (GCC bugs 105329, 107852).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(dmo_warnings INTERFACE -Wno-restrict -Wno-array-bounds -Wno-stringop-overflow -Wno-maybe-uninitialized)
endif()
if(DMO_WARNINGS_AS_ERRORS)
  target_compile_options(dmo_warnings INTERFACE -Werror)
endif()
if(DMO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(DMO_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
endif()

if(DMO_NATIVE)
  add_compile_options(-march=native)
endif()

file(GLOB DMO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
add_library(dmo STATIC ${DMO_SOURCES})
add_library(dmo::dmo ALIAS dmo)
target_include_directories(dmo PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                               PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(dmo PUBLIC OpenMP::OpenMP_CXX PRIVATE Eigen3::Eigen dmo_warnings)
target_compile_definitions(dmo PUBLIC DMO_VERSION="${PROJECT_VERSION}")

# zlib (optional): lets the VTU reader decode zlib-compressed data arrays,
# which meshio and VTK write by default. Without it such files are rejected.
find_package(ZLIB)
if(ZLIB_FOUND)
  target_link_libraries(dmo PRIVATE ZLIB::ZLIB)
  target_compile_definitions(dmo PRIVATE DMO_HAVE_ZLIB)
endif()

if(DMO_BUILD_APPS)
  add_subdirectory(apps)
endif()
# Python bindings (python/, before tests/, which tests them). The extension
# module links the static library, which must then be position independent.
# Sanitizer and fuzzer builds are skipped: an instrumented library cannot be
# loaded into an uninstrumented python3.
if(DMO_BUILD_PYTHON AND (DMO_SANITIZE OR DMO_TSAN OR DMO_BUILD_FUZZ))
  message(STATUS "Python bindings skipped in sanitizer and fuzzer builds")
elseif(DMO_BUILD_PYTHON)
  # Build for the system interpreter (it has Debian's python3-numpy), not for
  # one earlier on PATH; -DPython3_EXECUTABLE=... overrides. Found first, so
  # that missing Python headers skip the bindings instead of failing the build.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set_target_properties(dmo PROPERTIES POSITION_INDEPENDENT_CODE ON)
    add_subdirectory(python)
  else()
    message(STATUS "pybind11 or the Python headers not found: Python bindings skipped "
                   "(apt-get install pybind11-dev python3-dev)")
  endif()
endif()
if(DMO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DMO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The reader fuzz harness: libFuzzer targets (DMO_BUILD_FUZZ), else its corpus replay tests.
if(DMO_BUILD_FUZZ OR DMO_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
