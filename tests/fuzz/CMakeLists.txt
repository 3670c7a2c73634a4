# libFuzzer target over the YAML loaders (scenario, suite, harbour map, vessel asset) and the
# shard manifest check of `bench merge` (JSON, engine/analysis/src/shard_manifest_check.cpp), built
# on its own with clang (tools/fuzz): the loader sources and hydro/ compiled with
# -fsanitize=fuzzer,address,undefined. Not part of the main build (GCC, no libFuzzer).
cmake_minimum_required(VERSION 3.22)
project(usvsim_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
get_filename_component(_root ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
# The loaders are the config layer, and the mission checks of the planning layer: both
# folders whole, with hydro/.
file(GLOB _sources ${_root}/hydro/src/*.cpp ${_root}/engine/config/src/*.cpp
  ${_root}/engine/planning/src/*.cpp)
# The shard manifest check: one file of the analysis layer, with the metrics table it reads
# (a header of the simulation layer; neither pulls in Bullet).
list(APPEND _sources ${_root}/engine/analysis/src/shard_manifest_check.cpp)
add_executable(fuzz_loaders fuzz_loaders.cpp ${_sources})
target_include_directories(fuzz_loaders PRIVATE ${_root}/engine/config/include
  ${_root}/engine/planning/include ${_root}/hydro/include ${_root}/controllers/include
  ${_root}/engine/sim/include ${_root}/engine/analysis/src)
target_compile_options(fuzz_loaders PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined)
target_link_options(fuzz_loaders PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_definitions(fuzz_loaders PRIVATE USVSIM_SOURCE_DIR="${_root}")
target_link_libraries(fuzz_loaders PRIVATE Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json)
