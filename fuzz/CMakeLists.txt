# The reader fuzz harness (fuzz_reader.cpp), built two ways:
#  - DMO_BUILD_FUZZ (preset `fuzz`, clang): a libFuzzer target fuzz_<format> per
#    reader, driven by scripts/fuzz.sh;
#  - DMO_BUILD_TESTS (any compiler): fuzz_replay_<format>, the same harness fed
#    every file of corpus/<format>/, crashes/<format>/ and tests/data/bad/<format>_*
#    by replay_main.cpp, registered as the ctest fuzz_replay_<format>.
set(DMO_FUZZ_FORMATS off obj ply stl medit gmsh jigsaw vtk vtu tetgen)

if(DMO_BUILD_FUZZ)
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
  foreach(fmt ${DMO_FUZZ_FORMATS})
    add_executable(fuzz_${fmt} fuzz_reader.cpp)
    target_compile_definitions(fuzz_${fmt} PRIVATE DMO_FUZZ_FORMAT_${fmt} _GLIBCXX_ASSERTIONS)
    target_include_directories(fuzz_${fmt} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_compile_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,${DMO_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                                               -fno-omit-frame-pointer -g)
    target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,${DMO_FUZZ_SANITIZERS})
    target_link_libraries(fuzz_${fmt} PRIVATE dmo)
  endforeach()
elseif(DMO_BUILD_TESTS)
  foreach(fmt ${DMO_FUZZ_FORMATS})
    add_executable(fuzz_replay_${fmt} fuzz_reader.cpp replay_main.cpp)
    target_compile_definitions(fuzz_replay_${fmt} PRIVATE DMO_FUZZ_FORMAT_${fmt})
    target_include_directories(fuzz_replay_${fmt} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(fuzz_replay_${fmt} PRIVATE dmo dmo_warnings)
    file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${fmt}/*
                                       ${PROJECT_SOURCE_DIR}/tests/data/bad/${fmt}_*)
    add_test(NAME fuzz_replay_${fmt} COMMAND fuzz_replay_${fmt} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${fmt} ${inputs})
    set_tests_properties(fuzz_replay_${fmt} PROPERTIES TIMEOUT 120)
  endforeach()
endif()
