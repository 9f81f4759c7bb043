# sandbox/: one library per layer, each in its own folder, depending one way:
#   model (the scenario file model) <- simulation (Box2D world, loop state)
#   <- recording (observers: telemetry, summary, video, figures) <- run (one loop,
#   planning glue) <- experiments (sweeps, shards, aggregation) <- app (the carry CLI
#   and the window). docs/architecture.md.
configure_file(model/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sandbox/model/version.h @ONLY)

add_library(carry_model
  model/atomic_file.cpp
  model/course_loader.cpp
  model/param_blocks.cpp
  model/law_docs.cpp
  model/perimeter.cpp
  model/polyline.cpp
  model/robot_hardware.cpp
  model/rotation_prediction.cpp
  model/scenario.cpp
  model/scenario_loader.cpp
  model/scenario_writer.cpp
  model/sensor_keys.cpp
  model/sensor_loader.cpp
  model/yaml_comments.cpp
  model/yaml_reader.cpp
)
add_library(carry::model ALIAS carry_model)
target_include_directories(carry_model PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(carry_model PUBLIC carry::agents carry::obstacles carry::planning Eigen3::Eigen
                                  PRIVATE yaml-cpp)
carry_library(carry_model model HEADERS
  model/atomic_file.h model/bodies.h model/input_error.h model/polyline.h model/robot_hardware.h model/rotation_prediction.h model/scenario.h
  model/scenario_loader.h model/scenario_writer.h ${CMAKE_CURRENT_BINARY_DIR}/generated/sandbox/model/version.h)

add_library(carry_simulation
  simulation/breakdown.cpp
  simulation/floor_friction.cpp
  simulation/floor_patches.cpp
  simulation/robot_io.cpp
  simulation/sensor.cpp
  simulation/sensors/heading.cpp
  simulation/sensors/range_scan.cpp
  simulation/sensors/velocity.cpp
  simulation/simulation.cpp
  simulation/world.cpp
  simulation/world_def.cpp
  simulation/world_obstacles.cpp
)
add_library(carry::simulation ALIAS carry_simulation)
target_link_libraries(carry_simulation PUBLIC carry::model carry::agents carry::obstacles box2d::box2d Eigen3::Eigen)
carry_library(carry_simulation simulation HEADERS
  simulation/breakdown.h simulation/floor_friction.h simulation/floor_patches.h simulation/robot_io.h simulation/sensor.h simulation/simulation.h simulation/step_observer.h
  simulation/world.h simulation/world_def.h)

add_library(carry_recording
  recording/figure_recorder.cpp
  recording/progress.cpp
  recording/scene_capture.cpp
  recording/summary.cpp
  recording/summary_json.cpp
  recording/telemetry.cpp
  recording/video_recorder.cpp
)
add_library(carry::recording ALIAS carry_recording)
# video/'s headers that recording's expose hold plain data (scene.h, figures.h):
# OpenCV stays private.
target_link_libraries(carry_recording PUBLIC carry::simulation nlohmann_json::nlohmann_json PRIVATE carry::video)
carry_library(carry_recording recording HEADERS
  recording/figure_recorder.h recording/scene_capture.h recording/summary.h recording/summary_json.h
  recording/telemetry.h recording/video_recorder.h)

add_library(carry_run
  run/route.cpp
  run/run.cpp
  run/step_loop.cpp
)
add_library(carry::run ALIAS carry_run)
target_link_libraries(carry_run PUBLIC carry::recording carry::planning PRIVATE carry::video)
carry_library(carry_run run HEADERS run/route.h run/run.h run/step_loop.h)

add_library(carry_experiments
  experiments/aggregate.cpp
  experiments/slurm.cpp
  experiments/sweep.cpp
  experiments/sweep_folder.cpp
  experiments/sweep_runner.cpp
)
add_library(carry::experiments ALIAS carry_experiments)
target_link_libraries(carry_experiments PUBLIC carry::run PRIVATE carry::video yaml-cpp)
carry_library(carry_experiments experiments HEADERS
  experiments/aggregate.h experiments/slurm.h experiments/sweep.h experiments/sweep_folder.h experiments/sweep_runner.h)

add_library(carry_app
  app/commands.cpp
  app/course_edits.cpp
  app/live_values.cpp
  app/output_folder.cpp
  app/view_camera.cpp
  app/view_overlay.cpp
  app/view_recording.cpp
  app/view_report.cpp
  app/viewer.cpp
)
add_library(carry::app ALIAS carry_app)
target_link_libraries(carry_app PUBLIC carry::run carry::experiments PRIVATE carry::video)
carry_library(carry_app app HEADERS app/viewer.h)

# Everything at once.
add_library(carry_sandbox INTERFACE)
add_library(carry::sandbox ALIAS carry_sandbox)
target_link_libraries(carry_sandbox INTERFACE carry::app)
set_target_properties(carry_sandbox PROPERTIES EXPORT_NAME sandbox)
install(TARGETS carry_sandbox EXPORT carryTargets)

add_executable(carry app/carry_main.cpp)
target_link_libraries(carry PRIVATE carry::app CLI11::CLI11)
set_target_properties(carry PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS carry EXPORT carryTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
