# The engine in four layers, one folder and one static library each, the dependency arrows
# one way (docs/ARCHITECTURE.md, "Layers"): a layer links only the layers below it.
#   config    YAML reading, diagnostics, scenario spec, vessel assets, harbour maps
#   planning  paths, Dubins, guidance laws, mission resolution, path clearance (no Bullet)
#   sim       model (compile), simulation, Bullet world, sensors, allocation, plugin host,
#             worker isolation, metrics accumulation and telemetry writing
#   analysis  verification, the batch benchmark, its shards and statistics
# engine/LAYER/src holds the layer's sources (and its private headers), engine/LAYER/include
# the public headers it owns; both are globbed, so a new file joins its layer by where it is.
# cmake/UsvsimLayers.cmake checks at configure time, from the folders, that no source or
# header includes a header of a higher layer and that no layer links a higher one or, below
# usvsim_sim, Bullet.
set(USVSIM_LAYERS config planning sim analysis)

foreach(_layer ${USVSIM_LAYERS})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}/src/*.cpp)
  add_library(usvsim_${_layer} STATIC ${_sources})
  add_library(usvsim::${_layer} ALIAS usvsim_${_layer})
  target_include_directories(usvsim_${_layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${_layer}/include)
  target_link_libraries(usvsim_${_layer} PRIVATE usvsim_project)
  target_compile_options(usvsim_${_layer} PRIVATE $<$<CONFIG:Release>:-O3>)
endforeach()

target_link_libraries(usvsim_config PUBLIC usvsim_hydro yaml-cpp)
target_link_libraries(usvsim_planning PUBLIC usvsim_config)
target_link_libraries(usvsim_sim
  PUBLIC usvsim_planning usvsim_controller_abi nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::BULLET usvsim_ctrl_blocks ${CMAKE_DL_LIBS})
target_compile_definitions(usvsim_sim PRIVATE
  USVSIM_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/usvsim")
target_link_libraries(usvsim_analysis PUBLIC usvsim_sim nlohmann_json::nlohmann_json)
target_compile_definitions(usvsim_analysis PRIVATE USVSIM_VERSION="${PROJECT_VERSION}")

# The whole engine, for the CLI, the renderer, the Python module, tests and benchmarks.
add_library(usvsim_engine INTERFACE)
add_library(usvsim::engine ALIAS usvsim_engine)
target_link_libraries(usvsim_engine INTERFACE usvsim_analysis usvsim_sim usvsim_planning usvsim_config)

include(UsvsimLayers)
usvsim_check_layers(${CMAKE_CURRENT_SOURCE_DIR} ${USVSIM_LAYERS})

if(USVSIM_BUILD_RENDER AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()

file(GLOB USVSIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(usvsim ${USVSIM_CLI_SOURCES})
target_link_libraries(usvsim PRIVATE usvsim_engine CLI11::CLI11 usvsim_project)
if(TARGET usvsim_render)
  target_link_libraries(usvsim PRIVATE usvsim_render)
  target_compile_definitions(usvsim PRIVATE USVSIM_HAVE_RENDER=1)
endif()
target_compile_definitions(usvsim PRIVATE USVSIM_VERSION="${PROJECT_VERSION}" USVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Plugins are looked up next to the binary first (bin/../lib).
add_dependencies(usvsim usvsim_controllers)
install(TARGETS usvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
