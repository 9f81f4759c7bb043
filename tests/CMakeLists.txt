find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One test executable per library, each linking what it tests. Random order, and
# a test that asserts nothing fails. (No ';' in a test's name: ctest splits it there,
# and Catch2 2.13 takes one --warn only, so NoTests cannot guard it.)
function(carry_tests name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(carry_tests_${name} ${ARG_SOURCES})
  target_include_directories(carry_tests_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(carry_tests_${name} PRIVATE ${ARG_LIBRARIES} Catch2::Catch2WithMain)
  catch_discover_tests(carry_tests_${name} EXTRA_ARGS --order rand --warn NoAssertions)
endfunction()

# Paths, the carry executable, scenarios from text and the loop, for tests above agents/.
add_library(carry_test_support STATIC test_support.cpp)
target_include_directories(carry_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(carry_test_support PUBLIC carry::run $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_definitions(carry_test_support PRIVATE
  CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CARRY_EXE="$<TARGET_FILE:carry>")
add_dependencies(carry_test_support carry)

carry_tests(agents LIBRARIES carry::agents SOURCES
  agents/test_agent_batch.cpp
  agents/test_first_order_filter.cpp
  agents/test_goal_lines.cpp
  agents/test_avoidance_laws.cpp
  agents/test_gap_law_options.cpp
  agents/test_gap_defer.cpp
  agents/test_free_length_culling.cpp
  agents/test_law_registry.cpp
  agents/test_power_regressor.cpp
  agents/test_repulsive_term.cpp
  agents/test_safety_filter.cpp
  agents/test_team_silhouette.cpp
  agents/test_escape_law.cpp
  agents/test_local_map.cpp
  agents/test_map_law.cpp
  agents/test_transport_agent.cpp)

# The batch's common tick once more on its SSE2 code, whatever the processor has.
add_test(NAME "agents: a batch of plain agents steps as each agent does, on SSE2 (CARRY_NO_AVX2=1)"
         COMMAND carry_tests_agents "agents: a batch of plain agents steps as each agent does\\, bit for bit" --warn NoTests)
set_tests_properties("agents: a batch of plain agents steps as each agent does, on SSE2 (CARRY_NO_AVX2=1)"
                     PROPERTIES ENVIRONMENT "CARRY_NO_AVX2=1")

# Every file here: a shape's own test (obstacles/shapes/) is its file alone.
file(GLOB carry_obstacle_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/obstacles/test_*.cpp)
carry_tests(obstacles LIBRARIES carry::obstacles carry::simulation carry_test_support SOURCES ${carry_obstacle_tests})

carry_tests(planning LIBRARIES carry::planning carry::run carry_test_support SOURCES
  planning/test_planning.cpp)

# tests/sandbox/ by layer, as sandbox/ is: model, simulation, recording, run, app.
carry_tests(sandbox LIBRARIES carry::app carry_test_support SOURCES
  sandbox/simulation/reduced_model.cpp
  sandbox/app/test_bad_input.cpp
  sandbox/app/test_drawing_module.cpp
  sandbox/run/test_courses.cpp
  sandbox/simulation/test_double_precision.cpp
  sandbox/simulation/test_floor_friction.cpp
  sandbox/run/test_paper_behaviour.cpp
  sandbox/run/test_run_outputs.cpp
  sandbox/simulation/test_path_tracking.cpp
  sandbox/model/test_perimeter.cpp
  sandbox/simulation/test_realistic_robots.cpp
  sandbox/simulation/test_robot_hardware.cpp
  sandbox/model/test_rotation_prediction.cpp
  sandbox/model/test_scenario_loader.cpp
  sandbox/model/test_law_parameters.cpp
  sandbox/simulation/test_self_filter.cpp
  sandbox/simulation/test_safety_team.cpp
  sandbox/simulation/test_defer_team.cpp
  sandbox/simulation/test_sensors.cpp
  sandbox/simulation/test_sensor_errors.cpp
  sandbox/recording/test_float_text.cpp
  sandbox/recording/test_recording.cpp
  sandbox/simulation/test_steady_state.cpp
  sandbox/simulation/test_stop_on_stall.cpp
  sandbox/simulation/test_team_fixtures.cpp
  sandbox/simulation/test_batched_team.cpp
  sandbox/simulation/test_box2d_timer.cpp
  sandbox/simulation/test_world.cpp
  sandbox/model/test_yaml_comments.cpp)

# The same case with Box2D's profile clock asked for: the timed branch.
add_test(NAME "sandbox: Box2D's step timed in milliseconds with CARRY_BOX2D_PROFILE=1"
         COMMAND carry_tests_sandbox "Box2D's step times itself only when CARRY_BOX2D_PROFILE asks for it" --warn NoTests)
set_tests_properties("sandbox: Box2D's step timed in milliseconds with CARRY_BOX2D_PROFILE=1"
                     PROPERTIES ENVIRONMENT "CARRY_BOX2D_PROFILE=1")

carry_tests(experiments LIBRARIES carry::experiments carry::video carry_test_support SOURCES
  experiments/test_aggregate.cpp
  experiments/test_sweep.cpp
  experiments/test_sweep_folder.cpp)

carry_tests(video LIBRARIES carry::video carry::video_library carry_test_support SOURCES
  video/test_camera_plot.cpp
  video/test_mp4_output.cpp
  video/test_renderer.cpp)

# Integration: the MP4 plays in headless Chromium (runs in CI too).
add_test(NAME "video: the MP4 plays in a browser video element"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/browser_plays_mp4.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("video: the MP4 plays in a browser video element" PROPERTIES LABELS integration TIMEOUT 120)

# Integration: the interactive window under Xvfb with real X input (runs in CI too).
add_test(NAME "sandbox: carry view under Xvfb: pause, step, add, drag, toggle, save, quit"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/app/view_under_xvfb.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("sandbox: carry view under Xvfb: pause, step, add, drag, toggle, save, quit"
                     PROPERTIES LABELS integration TIMEOUT 120)

add_test(NAME "sandbox: carry view under Xvfb: every panel's widgets clicked, typed and saved, no display exits 1"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/app/view_panels_under_xvfb.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("sandbox: carry view under Xvfb: every panel's widgets clicked, typed and saved, no display exits 1"
                     PROPERTIES LABELS integration TIMEOUT 240)

add_test(NAME "sandbox: carry view under Xvfb keeps the file's values and reports what carry run does"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/app/view_truth_under_xvfb.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("sandbox: carry view under Xvfb keeps the file's values and reports what carry run does"
                     PROPERTIES LABELS integration TIMEOUT 180)

# Decentralization: agents/ may include Eigen and its own headers only.
add_test(NAME "agents: includes no Box2D, OpenCV, OMPL or sandbox header"
         COMMAND ${CMAKE_COMMAND} -DAGENTS_DIR=${PROJECT_SOURCE_DIR}/agents
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_agents_includes.cmake)

# The installed package: both examples built out of tree with find_package(carry), embed
# against the core component alone.
add_test(NAME "examples: embedding and a user-defined law, built out of tree against the installed package"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples_out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("examples: embedding and a user-defined law, built out of tree against the installed package"
                     PROPERTIES LABELS integration TIMEOUT 600)

# The public API: the installed headers hold no Box2D, OpenCV or JSON type and compile alone.
add_test(NAME "package: the installed headers hold no Box2D, OpenCV or JSON type and compile with Eigen alone"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_headers.sh ${PROJECT_BINARY_DIR})
set_tests_properties("package: the installed headers hold no Box2D, OpenCV or JSON type and compile with Eigen alone"
                     PROPERTIES TIMEOUT 300)

# Layers: no include cycle between files, every include one way (check_include_graph.py).
add_test(NAME "architecture: no include cycle, every layer includes only the layers below it"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_include_graph.py ${PROJECT_SOURCE_DIR})

# Integration: a real single-node Slurm (munged, slurmctld, slurmd on localhost) runs a
# sweep's emitted array script; its merged results equal a local run's.
add_test(NAME "experiments: a sweep as a real Slurm job array gives the local run's results"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/slurm_sweep.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("experiments: a sweep as a real Slurm job array gives the local run's results"
                     PROPERTIES LABELS integration TIMEOUT 600 SKIP_REGULAR_EXPRESSION "^SKIP:")

# Integration: failed writes on a real full disk (a tmpfs the test mounts, as root).
add_test(NAME "sandbox: outputs on a full disk are named and exit 1 with whole rows and no temporary files"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/app/full_disk.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("sandbox: outputs on a full disk are named and exit 1 with whole rows and no temporary files"
                     PROPERTIES LABELS integration TIMEOUT 120 SKIP_REGULAR_EXPRESSION "^SKIP:")

# The Python package (sandbox/python/), with pytest under Debian's python3, one test per
# file; carry's executable and source for the comparisons with the CLI.
if(CARRY_BUILD_PYTHON)
  set(carry_pytests
    "test_scenario.py|python: scenarios loaded, changed and written, errors as the CLI gives them"
    "test_simulation.py|python: a Simulation stepped from Python gives carry run's summary and telemetry"
    "test_run_sweep.py|python: carry.run and carry.sweep write what carry run and carry sweep write"
    "test_laws.py|python: laws written in Python run from scenario files, pass the decentralization check, equal the C++ laws"
    "test_interrupt.py|python: Ctrl-C raises KeyboardInterrupt and leaves the outputs valid"
    "test_examples.py|python: the examples in examples/python run and write their figures and MP4")
  add_test(NAME "sandbox: Box2D's timer calls bind to carry's in the carry executable and the Python module"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/simulation/box2d_timer_binding.sh
                   $<TARGET_FILE:carry> ${PROJECT_BINARY_DIR}/python ${Python_EXECUTABLE})
  foreach(entry IN LISTS carry_pytests)
    string(REPLACE "|" ";" parts "${entry}")
    list(GET parts 0 file)
    list(GET parts 1 name)
    add_test(NAME "${name}" COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${CMAKE_CURRENT_SOURCE_DIR}/python/${file} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties("${name}" PROPERTIES TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR}/python;CARRY_EXE=$<TARGET_FILE:carry>;CARRY_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
