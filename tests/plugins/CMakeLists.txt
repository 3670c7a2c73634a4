# Test-only controller plugins for tests/integration/plugin_host.cpp (and, faulty_*,
# tests/integration/faulty_plugins.cpp), in
# ${PROJECT_BINARY_DIR}/tests/plugins (never installed, not in the plugin search path):
#   usvsim_controller_test_abi99        declares ABI major 99
#   usvsim_controller_test_short        declares a descriptor shorter than the host's
#   usvsim_controller_test_create_fails create() fails with its own message
#   usvsim_controller_test_nan          returns NaN (fy; thrust[1] with {mode: thrust})
#   usvsim_controller_test_abi10        built against a frozen copy of the ABI 1.0 structs
#   usvsim_controller_test_realised     ABI 1.1: echoes the realised forces it is given
#   usvsim_controller_test_abi13        declares ABI 1.3 and its descriptor (copy_state, no
#                                       config_keys; a trap where 1.4 put it)
#   usvsim_controller_test_badkeys      its key table (ABI 1.4) lists a key twice
# Written in C: they also prove that controller_abi.h is valid C.
set(_usvsim_test_plugin_dir ${PROJECT_BINARY_DIR}/tests/plugins)
# usvsim_test_plugins builds all of them (the integration and regression tests depend on it).
add_custom_target(usvsim_test_plugins)
# usvsim_test_plugin(TARGET SOURCE TESTS...): a C11 plugin module in that folder, its
# warnings errors, built before the TESTS that load it.
function(usvsim_test_plugin _tgt _src)
  add_library(${_tgt} MODULE ${_src})
  add_dependencies(usvsim_test_plugins ${_tgt})
  set_target_properties(${_tgt} PROPERTIES PREFIX "" C_STANDARD 11 C_STANDARD_REQUIRED ON
    C_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${_usvsim_test_plugin_dir})
  target_compile_options(${_tgt} PRIVATE -Wall -Wextra -Werror)
  foreach(_t ${ARGN})
    if(TARGET ${_t})
      add_dependencies(${_t} ${_tgt})
    endif()
  endforeach()
endfunction()
foreach(_kind abi99 short create_fails nan abi13 badkeys)
  set(_tgt usvsim_controller_test_${_kind})
  usvsim_test_plugin(${_tgt} test_plugin.c integration_plugin_host integration_plugin_config)
  string(TOUPPER ${_kind} _KIND)
  target_compile_definitions(${_tgt} PRIVATE TEST_PLUGIN_${_KIND}=1 TEST_PLUGIN_NAME="test_${_kind}")
  target_compile_options(${_tgt} PRIVATE -Wpedantic)
  target_link_libraries(${_tgt} PRIVATE usvsim_controller_abi usvsim_sanitize)
endforeach()
foreach(_kind abi10 realised)
  set(_tgt usvsim_controller_test_${_kind})
  usvsim_test_plugin(${_tgt} test_plugin_${_kind}.c integration_plugin_host
    integration_plugin_config)
  target_compile_options(${_tgt} PRIVATE -Wpedantic)
  target_link_libraries(${_tgt} PRIVATE usvsim_controller_abi usvsim_sanitize m)
endforeach()
# Faulty plugins (faulty_plugin.c): from t = 3 s each one misbehaves as its name says.
#   segv abort exit0 hang nan_diag err_overrun err_overrun_big; ctor crashes inside dlopen;
#   segv_dfl restores the default SIGSEGV action first, term_blocked hangs with SIGTERM
#   blocked, close_fds closes every descriptor of the process and goes on controlling.
foreach(_kind segv abort exit0 hang nan_diag err_overrun err_overrun_big ctor segv_dfl
    term_blocked close_fds)
  set(_tgt usvsim_controller_faulty_${_kind})
  usvsim_test_plugin(${_tgt} faulty_plugin.c integration_faulty_plugins
    integration_durable_output integration_validate_plugins)
  string(TOUPPER ${_kind} _KIND)
  target_compile_definitions(${_tgt} PRIVATE FAULT_${_KIND}=1 FAULTY_NAME="faulty_${_kind}"
    _DEFAULT_SOURCE=1)
  # No sanitizer: the faults are the point (ASan would report them itself, in the child).
  target_link_libraries(${_tgt} PRIVATE usvsim_controller_abi m)
endforeach()
# The host test also loads the real plugins; the example test installs the whole build.
foreach(_t integration_plugin_host integration_example_plugin)
  if(TARGET ${_t})
    add_dependencies(${_t} usvsim_controllers)
  endif()
endforeach()
# The example test drives the same cmake that configured this build.
if(TARGET integration_example_plugin)
  target_compile_definitions(integration_example_plugin PRIVATE
    USVSIM_CMAKE_COMMAND="${CMAKE_COMMAND}")
endif()
# hostile_text: its step fails with an error text full of Markdown, CSV and terminal structure.
usvsim_test_plugin(usvsim_controller_hostile_text hostile_text_plugin.c
  integration_bench_failed_runs)
target_link_libraries(usvsim_controller_hostile_text PRIVATE usvsim_controller_abi)
