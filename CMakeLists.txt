cmake_minimum_required(VERSION 3.22)
project(dmo VERSION 0.1.0 LANGUAGES CXX DESCRIPTION "Discrete Mesh Optimization")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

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

# One library per layer (scripts/check-layers.sh checks that includes only go
# downwards); each links only the layers below it, so a library user who
# needs no file formats links dmo::optimizer without dmo::io. dmo::dmo is all
# of them. The internal headers (src/) are private to the layers.
set(DMO_LAYERS mesh metrics geometry io surface optimizer)
function(dmo_add_layer name)
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(dmo_${name} STATIC ${sources})
  add_library(dmo::${name} ALIAS dmo_${name})
  set_target_properties(dmo_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(dmo_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         PRIVATE ${PROJECT_SOURCE_DIR}/src)
  # Build-only dependencies stay out of the installed package: the warning flags.
  target_link_libraries(dmo_${name} PUBLIC ${ARGN} OpenMP::OpenMP_CXX PRIVATE $<BUILD_INTERFACE:dmo_warnings>)
endfunction()
dmo_add_layer(mesh)
dmo_add_layer(metrics dmo_mesh)
dmo_add_layer(geometry dmo_mesh)
dmo_add_layer(io dmo_mesh)
dmo_add_layer(surface dmo_geometry dmo_metrics dmo_mesh)
dmo_add_layer(optimizer dmo_surface dmo_geometry dmo_metrics dmo_mesh)
# Eigen (header-only) fits the surface patches; compiled into the library.
target_link_libraries(dmo_surface PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_definitions(dmo_mesh PUBLIC DMO_VERSION="${PROJECT_VERSION}")

add_library(dmo INTERFACE)
add_library(dmo::dmo ALIAS dmo)
target_link_libraries(dmo INTERFACE dmo_optimizer dmo_io)

# zlib (optional): lets the VTU reader decode zlib-compressed data arrays,
# which meshio and VTK write by default. Without it such files are rejected.
find_package(ZLIB)
if(ZLIB_FOUND)
  target_link_libraries(dmo_io PRIVATE ZLIB::ZLIB)
  target_compile_definitions(dmo_io PRIVATE DMO_HAVE_ZLIB)
endif()

# cmake --install: library, headers, CMake package and pkg-config file.
include(cmake/DmoInstall.cmake)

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
    foreach(layer ${DMO_LAYERS})
      set_target_properties(dmo_${layer} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endforeach()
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
