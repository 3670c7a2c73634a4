# The plain-C plugin ABI (header only) and the reusable ADRC building blocks.
add_library(usvsim_controller_abi INTERFACE)
add_library(usvsim::controller_abi ALIAS usvsim_controller_abi)
target_include_directories(usvsim_controller_abi INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

add_library(usvsim_ctrl_blocks INTERFACE)
add_library(usvsim::ctrl_blocks ALIAS usvsim_ctrl_blocks)
target_include_directories(usvsim_ctrl_blocks INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/blocks/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(usvsim_ctrl_blocks INTERFACE cxx_std_20)
# Installed as usvsim::controller_abi and usvsim::ctrl_blocks (the names in-tree aliases use).
set_target_properties(usvsim_controller_abi PROPERTIES EXPORT_NAME controller_abi)
set_target_properties(usvsim_ctrl_blocks PROPERTIES EXPORT_NAME ctrl_blocks)

# usvsim_add_controller(NAME SOURCES...) builds build/lib/usvsim_controller_NAME.so with
# hidden visibility: only the ABI entry point is exported.
function(usvsim_add_controller name)
  add_library(usvsim_controller_${name} MODULE ${ARGN})
  set_target_properties(usvsim_controller_${name} PROPERTIES PREFIX ""
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
  target_link_libraries(usvsim_controller_${name} PRIVATE usvsim_controller_abi usvsim_ctrl_blocks usvsim_project)
  install(TARGETS usvsim_controller_${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/usvsim)
  add_dependencies(usvsim_controllers usvsim_controller_${name})
endfunction()

# usvsim_controllers builds every in-tree plugin: the CLI, the Python module and the tests that
# load plugins depend on it. Each folder controllers/NAME/ with a CMakeLists.txt is a plugin
# (blocks/, include/ and the out-of-tree examples/ are not).
add_custom_target(usvsim_controllers)
file(GLOB _ctrl_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir ${_ctrl_dirs})
  get_filename_component(_name ${_dir} NAME)
  if(IS_DIRECTORY ${_dir} AND EXISTS ${_dir}/CMakeLists.txt AND NOT _name STREQUAL "examples")
    add_subdirectory(${_name})
  endif()
endforeach()
