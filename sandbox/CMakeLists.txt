# sandbox/: one library per layer, each in its own folder, depending one way:
#   model (the scenario file model) <- simulation (Box2D world, loop state)
#   <- recording (observers: telemetry, summary, video, figures) <- run (one loop,
#   planning glue) <- app (the carry CLI and the window).
configure_file(model/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sandbox/model/version.h @ONLY)

add_library(carry_model
  model/atomic_file.cpp
  model/course_loader.cpp
  model/perimeter.cpp
  model/polyline.cpp
  model/scenario.cpp
  model/scenario_loader.cpp
  model/scenario_writer.cpp
  model/yaml_reader.cpp
)
add_library(carry::model ALIAS carry_model)
target_include_directories(carry_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                              $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(carry_model PUBLIC carry::agents carry::obstacles carry::planning Eigen3::Eigen
                                  PRIVATE yaml-cpp)

add_library(carry_simulation
  simulation/breakdown.cpp
  simulation/floor_friction.cpp
  simulation/simulation.cpp
  simulation/world.cpp
)
add_library(carry::simulation ALIAS carry_simulation)
target_link_libraries(carry_simulation PUBLIC carry::model carry::agents carry::obstacles box2d::box2d Eigen3::Eigen)

add_library(carry_recording
  recording/figure_recorder.cpp
  recording/json_writer.cpp
  recording/progress.cpp
  recording/scene_capture.cpp
  recording/summary.cpp
  recording/telemetry.cpp
  recording/video_recorder.cpp
)
add_library(carry::recording ALIAS carry_recording)
target_link_libraries(carry_recording PUBLIC carry::simulation carry::video)

add_library(carry_run
  run/route.cpp
  run/run.cpp
  run/step_loop.cpp
)
add_library(carry::run ALIAS carry_run)
target_link_libraries(carry_run PUBLIC carry::recording carry::planning)

add_library(carry_app
  app/viewer.cpp
)
add_library(carry::app ALIAS carry_app)
target_link_libraries(carry_app PUBLIC carry::run)

# Everything at once, for the tests and the benchmarks.
add_library(carry_sandbox INTERFACE)
add_library(carry::sandbox ALIAS carry_sandbox)
target_link_libraries(carry_sandbox INTERFACE carry::app)

add_executable(carry app/carry_main.cpp)
target_link_libraries(carry PRIVATE carry::app CLI11::CLI11)
set_target_properties(carry PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
