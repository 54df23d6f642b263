# A program built against an installed dmo (scripts/check-install.sh):
# cmake -S tests/install_consumer -B build -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(dmo_install_consumer LANGUAGES CXX)

find_package(dmo 0.1 REQUIRED CONFIG)
message(STATUS "dmo ${dmo_VERSION} from ${dmo_DIR}")

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE dmo::dmo)
target_compile_features(consumer PRIVATE cxx_std_20)
