# One libFuzzer target per reader: fuzz_<format>, all built from fuzz_reader.cpp.
# Driven by scripts/fuzz.sh (cmake --preset fuzz && cmake --build --preset fuzz -j2).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DMO_BUILD_FUZZ needs clang (libFuzzer): configure with the 'fuzz' preset "
                      "or -DCMAKE_CXX_COMPILER=clang++ (got ${CMAKE_CXX_COMPILER_ID})")
endif()

# The readers live in the dmo library, so the library itself must carry the
# coverage instrumentation (fuzzer-no-link) and the sanitizers; otherwise
# libFuzzer only sees the harness (~65 edges) and ASan misses overflows in the
# readers. UBSan findings abort (no recovery) so libFuzzer reports them as crashes.
# _GLIBCXX_ASSERTIONS turns out-of-range std::vector/std::string indexing into aborts.
set(DMO_FUZZ_SANITIZERS address,undefined)
foreach(layer ${DMO_LAYERS})
  target_compile_options(dmo_${layer} PRIVATE -fsanitize=fuzzer-no-link,${DMO_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                                              -fno-omit-frame-pointer -g)
  target_compile_definitions(dmo_${layer} PRIVATE _GLIBCXX_ASSERTIONS)
endforeach()

foreach(fmt off obj ply stl medit gmsh jigsaw vtk vtu tetgen)
  add_executable(fuzz_${fmt} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${fmt} PRIVATE DMO_FUZZ_FORMAT_${fmt} _GLIBCXX_ASSERTIONS)
  target_include_directories(fuzz_${fmt} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,${DMO_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer -g)
  target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,${DMO_FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${fmt} PRIVATE dmo)
endforeach()
