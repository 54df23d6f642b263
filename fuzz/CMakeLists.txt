# One libFuzzer target per reader: fuzz_<format>, all built from fuzz_reader.cpp.
foreach(fmt off obj ply stl medit gmsh jigsaw vtk vtu tetgen)
  add_executable(fuzz_${fmt} fuzz_reader.cpp)
  target_compile_definitions(fuzz_${fmt} PRIVATE DMO_FUZZ_FORMAT_${fmt})
  target_include_directories(fuzz_${fmt} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${fmt} PRIVATE dmo)
endforeach()
