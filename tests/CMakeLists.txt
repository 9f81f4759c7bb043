find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_executable(carry_tests
  agents/test_first_order_filter.cpp
  agents/test_goal_lines.cpp
  agents/test_power_regressor.cpp
  agents/test_repulsive_term.cpp
  agents/test_transport_agent.cpp
  obstacles/test_obstacles.cpp
  obstacles/test_range_sensor.cpp
  planning/test_planning.cpp
  sandbox/test_bad_input.cpp
  sandbox/reduced_model.cpp
  sandbox/test_courses.cpp
  sandbox/test_double_precision.cpp
  sandbox/test_floor_friction.cpp
  sandbox/test_paper_behaviour.cpp
  sandbox/test_path_tracking.cpp
  sandbox/test_perimeter.cpp
  sandbox/test_scenario_loader.cpp
  sandbox/test_steady_state.cpp
  sandbox/test_world.cpp
  test_support.cpp
  video/test_camera_plot.cpp
  video/test_mp4_output.cpp
)
target_include_directories(carry_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(carry_tests PRIVATE carry::sandbox carry::video Catch2::Catch2WithMain)
target_compile_definitions(carry_tests PRIVATE
  CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CARRY_EXE="$<TARGET_FILE:carry>")
add_dependencies(carry_tests carry)

# Random order, and a test that asserts nothing fails.
catch_discover_tests(carry_tests EXTRA_ARGS --order rand --warn NoAssertions)

# Integration: the MP4 plays in headless Chromium (runs in CI too).
add_test(NAME "video: the MP4 plays in a browser video element"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/video/browser_plays_mp4.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("video: the MP4 plays in a browser video element" PROPERTIES LABELS integration TIMEOUT 120)

# Integration: the interactive window under Xvfb with real X input (runs in CI too).
add_test(NAME "sandbox: carry view under Xvfb: pause, step, add, drag, toggle, save, quit"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sandbox/view_under_xvfb.sh $<TARGET_FILE:carry> ${PROJECT_SOURCE_DIR})
set_tests_properties("sandbox: carry view under Xvfb: pause, step, add, drag, toggle, save, quit"
                     PROPERTIES LABELS integration TIMEOUT 120)

# Decentralization: agents/ may include Eigen and its own headers only.
add_test(NAME "agents: includes no Box2D, OpenCV, OMPL or sandbox header"
         COMMAND ${CMAKE_COMMAND} -DAGENTS_DIR=${PROJECT_SOURCE_DIR}/agents
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_agents_includes.cmake)

# The installed package: both examples built out of tree with find_package(carry).
add_test(NAME "examples: embedding and a user-defined law, built out of tree against the installed package"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples_out_of_tree.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("examples: embedding and a user-defined law, built out of tree against the installed package"
                     PROPERTIES LABELS integration TIMEOUT 600)
