# dmo_bench: Google Benchmark throughput of dmo::optimize on generated meshes
# (jittered Kuhn tet cube, jittered planar triangle square). See bench/README.md.
find_package(benchmark REQUIRED)

add_executable(dmo_bench dmo_bench.cpp)
# The mesh generators are shared with the tests (tests/support/test_meshes.hpp).
target_include_directories(dmo_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(dmo_bench PRIVATE dmo benchmark::benchmark dmo_warnings)
