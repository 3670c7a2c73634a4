# The engine in four layers, one static library each, the dependency arrows one way
# (docs/ARCHITECTURE.md, "Layers"): a layer links only the layers below it.
#   usvsim_config    YAML reading, diagnostics, scenario spec, vessel assets, harbour maps
#   usvsim_planning  paths, Dubins, guidance laws, mission resolution, path clearance (no Bullet)
#   usvsim_sim       model (compile), simulation, Bullet world, sensors, allocation, plugin host,
#                    worker isolation, metrics accumulation and telemetry writing
#   usvsim_analysis  verification, the batch benchmark, its shards and statistics
# Each layer's sources are listed here, and so are the public headers it owns (in
# engine/include/usvsim): cmake/UsvsimLayers.cmake checks at configure time that no source or
# header includes a header of a higher layer and that no layer links a higher one or, below
# usvsim_sim, Bullet.
set(USVSIM_LAYER_config_SOURCES diagnostic yaml_reader yaml_prescan scenario vessel_asset map)
set(USVSIM_LAYER_config_HEADERS diagnostic yaml_reader scenario vessel_asset map planar guidance_kind)
set(USVSIM_LAYER_planning_SOURCES path dubins guidance mission clearance)
set(USVSIM_LAYER_planning_HEADERS path dubins guidance mission clearance)
set(USVSIM_LAYER_sim_SOURCES model simulation simulation_io physics_world sensors allocation plugin_host
  plugin_probe plugin_config isolation result_wire metrics telemetry)
set(USVSIM_LAYER_sim_HEADERS model simulation sim_state physics_world sensors allocation plugin_host isolation
  controller metrics telemetry)
set(USVSIM_LAYER_analysis_SOURCES verify bench bench_report bench_shard bench_stats)
set(USVSIM_LAYER_analysis_HEADERS verify bench bench_stats)
set(USVSIM_LAYERS config planning sim analysis)

foreach(_layer ${USVSIM_LAYERS})
  list(TRANSFORM USVSIM_LAYER_${_layer}_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)
  list(TRANSFORM USVSIM_LAYER_${_layer}_SOURCES APPEND .cpp)
  add_library(usvsim_${_layer} STATIC ${USVSIM_LAYER_${_layer}_SOURCES})
  add_library(usvsim::${_layer} ALIAS usvsim_${_layer})
  target_include_directories(usvsim_${_layer} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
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
foreach(_ctrl adrc pid)
  if(TARGET usvsim_controller_${_ctrl})
    add_dependencies(usvsim usvsim_controller_${_ctrl})
  endif()
endforeach()
install(TARGETS usvsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
