include(GoogleTest)
find_package(GTest REQUIRED)

# One executable per test file; the folder is the CTest label
# (unit, integration, regression, render).
foreach(label unit integration regression render)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${label}/*.cpp)
  if(label STREQUAL "render" AND NOT TARGET usvsim_render)
    message(STATUS "usvsim: render tests skipped (no usvsim_render target: USVSIM_BUILD_RENDER=OFF)")
    continue()
  endif()
  foreach(src ${_tests})
    get_filename_component(name ${src} NAME_WE)
    set(tgt ${label}_${name})
    add_executable(${tgt} ${src})
    # Dependency discipline: hydro_* tests link the pure physics only (proving hydro/ stands
    # alone), planning_* tests the planning layer only (path, Dubins, guidance, mission: proving
    # it builds and links without Bullet or the simulation), ctrl_* tests the controller
    # building blocks only, everything else the engine.
    if(name MATCHES "^hydro_")
      set(_dep usvsim_hydro)
    elseif(name MATCHES "^planning_")
      set(_dep usvsim_planning)
    elseif(name MATCHES "^ctrl_")
      set(_dep usvsim_ctrl_blocks usvsim_controller_abi)
    else()
      set(_dep usvsim_engine)
    endif()
    target_link_libraries(${tgt} PRIVATE ${_dep} GTest::gtest GTest::gmock GTest::gtest_main usvsim_project)
    target_include_directories(${tgt} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    if(label STREQUAL "render" AND TARGET usvsim_render)
      target_link_libraries(${tgt} PRIVATE usvsim_render)
    endif()
    target_compile_definitions(${tgt} PRIVATE
      USVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" USVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
      USVSIM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp/${tgt}")
    set_target_properties(${tgt} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    # unit_adrc_model and unit_adrc_prefilter load the adrc and adrc_model plugins.
    if(tgt STREQUAL "unit_adrc_model" OR tgt STREQUAL "unit_adrc_prefilter")
      add_dependencies(${tgt} usvsim_controllers)
      target_link_libraries(${tgt} PRIVATE usvsim_ctrl_blocks)
    endif()
    # Integration and regression tests drive the CLI and load the plugins: build them first.
    if(label STREQUAL "integration" OR label STREQUAL "regression")
      add_dependencies(${tgt} usvsim usvsim_controllers usvsim_test_plugins)
    endif()
    gtest_discover_tests(${tgt} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${label}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 30)
  endforeach()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/plugins/CMakeLists.txt)
  add_subdirectory(plugins)
endif()

# The tuning procedure (tools/tune.py) end to end on a tiny budget: it must run the CLI, search,
# and write a controller file that names its plugin.
add_test(NAME tools.tune_smoke
  COMMAND sh -c "rm -rf \"$1\" && /usr/bin/python3 tools/tune.py pid --evals 3 --duration 20 --max-speed-shortfall 1 --seeds 1 --cases scenarios/paper/calm.yaml --jobs 1 --out \"$1\" --usvsim \"$2\" && grep -q 'plugin: pid' \"$1\"/pid_l0.01/best.yaml" _
    ${CMAKE_CURRENT_BINARY_DIR}/tmp/tune_smoke $<TARGET_FILE:usvsim>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.tune_smoke PROPERTIES LABELS integration)

# The mean-force breakdown tool (tools/wave_forces): --heading sets the vessel's heading to the
# waves, and a value that is not a number is refused with exit 2.
add_test(NAME tools.wave_forces_heading
  COMMAND sh -c "\"$1\" --heading 135 --regular 3 --ka 0.05 --seconds 20 --skip 5 | grep -q 'heading 135 deg' && \"$1\" --heading 135 --regular 3 --ka 0.05 --seconds 20 --skip 5 | grep -q 'mean drift force along the waves' && { \"$1\" --heading x 2>/dev/null; test $? -eq 2; }" _
    $<TARGET_FILE:wave_forces>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.wave_forces_heading PROPERTIES LABELS unit)

# Its reflection row (docs/WAVES.md, reflected short waves): downwave (positive along the
# waves) in short head waves with the term, zero with --no-reflection; a yaw spring period that is not positive is
# refused with exit 2.
add_test(NAME tools.wave_forces_reflection
  COMMAND sh -c "\"$1\" --regular 1.5 --ka 0.05 --seconds 60 --skip 20 --yaw-period 10 | grep -Eq '^  reflection +[0-9]+[.][0-9]*[1-9]' && \"$1\" --regular 1.5 --ka 0.05 --seconds 60 --skip 20 --no-reflection | grep -Eq '^  reflection +0[.]0000 +0[.]0000' && { \"$1\" --yaw-period 0 2>/dev/null; test $? -eq 2; }" _
    $<TARGET_FILE:wave_forces>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.wave_forces_reflection PROPERTIES LABELS unit)

# tools/tune.py's start point is the plugins' key table (ABI 1.4, `usvsim plugins --config`).
add_test(NAME python.tune_start
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_tune_start.py
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.tune_start PROPERTIES LABELS python TIMEOUT 300
  ENVIRONMENT "USVSIM_BIN=$<TARGET_FILE:usvsim>;USVSIM_PLUGIN_PATH=${PROJECT_BINARY_DIR}/lib")

# A real single-node SLURM (tests/cluster/slurm_single_node.sh): munged, slurmctld and slurmd
# as root on localhost, a 4-shard array of a tiny suite with a dependent merge, compared with
# the unsharded run. Skipped (exit 77) when not root or slurm-wlm/munge are missing.
add_test(NAME cluster.slurm_single_node
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_single_node.sh $<TARGET_FILE:usvsim>
    ${CMAKE_CURRENT_BINARY_DIR}/tmp/cluster
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cluster.slurm_single_node PROPERTIES LABELS cluster SKIP_RETURN_CODE 77
  TIMEOUT 420 RUN_SERIAL TRUE)

# The Python package's pytest suites (python/tests, label python): one CTest test per file,
# against the package in the build tree, from the repository root.
if(TARGET _usvsim)
  foreach(_py api controller env readme)
    add_test(NAME python.${_py}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
        ${PROJECT_SOURCE_DIR}/python/tests/test_${_py}.py
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${_py} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;USVSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# Size limits of our code: no function over 80 lines, no file over 600, except the
# commented entries of tools/size_allowlist.txt (each with its owner and reason); the scanner's
# own self-test first.
add_test(NAME tools.size_check
  COMMAND sh -c "/usr/bin/python3 tools/size_check.py --self-test && /usr/bin/python3 tools/size_check.py"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.size_check PROPERTIES LABELS unit)
