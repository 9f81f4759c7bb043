# The Box2D world, scenario loading, the fixed-step loop, telemetry and the CLI.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sandbox/version.h @ONLY)

add_library(carry_sandbox
  course_loader.cpp
  floor_friction.cpp
  json_writer.cpp
  perimeter.cpp
  progress.cpp
  route.cpp
  run.cpp
  scenario_loader.cpp
  scenario_writer.cpp
  scene_capture.cpp
  simulation.cpp
  summary.cpp
  telemetry.cpp
  viewer.cpp
  world.cpp
  yaml_reader.cpp
)
add_library(carry::sandbox ALIAS carry_sandbox)
target_include_directories(carry_sandbox PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(carry_sandbox PUBLIC carry::agents carry::obstacles carry::planning carry::video box2d::box2d yaml-cpp Eigen3::Eigen)

add_executable(carry carry_main.cpp)
target_link_libraries(carry PRIVATE carry::sandbox CLI11::CLI11)
set_target_properties(carry PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
