# sandbox/: one library per layer, each in its own folder, depending one way:
#   model (the scenario file model) <- simulation (Box2D world, loop state)
#   <- recording (observers: telemetry, summary, figure data) <- run (one loop,
#   planning glue) <- experiments (sweeps, shards, aggregation) <- drawing (the MP4s,
#   figures and plots, through video/) <- app (the carry CLI and the window).
# The installed package has two components (docs/architecture.md): core, every layer up
# to experiments, needing Eigen, Box2D and yaml-cpp; video, drawing and video/, needing
# OpenCV and cairo. JSON stays inside the libraries ($<BUILD_INTERFACE:...>).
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
                                  PRIVATE yaml-cpp box2d::box2d)
carry_library(carry_model model COMPONENT core HEADERS
  model/bodies.h model/input_error.h model/polyline.h model/robot_hardware.h model/rotation_prediction.h
  model/scenario.h model/scenario_loader.h model/scenario_writer.h
  ${CMAKE_CURRENT_BINARY_DIR}/generated/sandbox/model/version.h)

add_library(carry_simulation
  simulation/box2d_timer.cpp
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
# Box2D is PUBLIC in the tree (world.h, sensor.h: the layers above read the world) and
# private to the installed package, whose simulation.h holds the world behind a pointer.
target_link_libraries(carry_simulation PUBLIC carry::model carry::agents carry::obstacles Eigen3::Eigen
                                              $<BUILD_INTERFACE:box2d::box2d> PRIVATE box2d::box2d)
carry_library(carry_simulation simulation COMPONENT core HEADERS
  simulation/robot_io.h simulation/simulation.h simulation/step_observer.h)

add_library(carry_recording
  recording/figure_recorder.cpp
  recording/progress.cpp
  recording/scene_capture.cpp
  recording/summary.cpp
  recording/summary_json.cpp
  recording/float_text.cpp
  recording/telemetry.cpp
  recording/video_options.cpp
)
add_library(carry::recording ALIAS carry_recording)
target_link_libraries(carry_recording PUBLIC carry::simulation $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
carry_library(carry_recording recording COMPONENT core HEADERS
  recording/summary.h recording/telemetry.h recording/video_options.h)

add_library(carry_run
  run/drawing.cpp
  run/route.cpp
  run/run.cpp
  run/step_loop.cpp
)
add_library(carry::run ALIAS carry_run)
target_link_libraries(carry_run PUBLIC carry::recording carry::planning)
# drawing.h's plain data, filled here and drawn by the video component.
carry_library(carry_run run COMPONENT core HEADERS run/drawing.h run/run.h run/step_loop.h
  ${PROJECT_SOURCE_DIR}/video/figure_data.h ${PROJECT_SOURCE_DIR}/video/plot_data.h)

add_library(carry_experiments
  experiments/aggregate.cpp
  experiments/aggregate_plots.cpp
  experiments/slurm.cpp
  experiments/sweep_table.cpp
  experiments/sweep.cpp
  experiments/sweep_axes.cpp
  experiments/sweep_folder.cpp
  experiments/sweep_runner.cpp
)
add_library(carry::experiments ALIAS carry_experiments)
target_link_libraries(carry_experiments PUBLIC carry::run PRIVATE yaml-cpp)
carry_library(carry_experiments experiments COMPONENT core HEADERS
  experiments/aggregate.h experiments/sweep.h experiments/sweep_runner.h)

carry_component(carry_core core LIBRARIES carry::agents carry::obstacles carry::planning carry::model
                carry::simulation carry::recording carry::run carry::experiments)

add_library(carry_drawing
  drawing/video_drawing.cpp
  drawing/video_recorder.cpp
)
add_library(carry::drawing ALIAS carry_drawing)
target_link_libraries(carry_drawing PUBLIC carry::run PRIVATE carry::video_library)
carry_library(carry_drawing drawing COMPONENT video HEADERS drawing/video_drawing.h drawing/video_recorder.h)

carry_component(carry_video_component video LIBRARIES carry::core carry::drawing)

# The commands (the executable's half that draws nothing), and the window (drawn, as the
# MP4s are, by video/): the executable loads the drawing side as a module, carry_drawing.so,
# only in the commands that draw (drawing_module.h), so that the others start in milliseconds.
add_library(carry_commands
  app/commands.cpp
  app/drawing_module.cpp
  app/output_folder.cpp
)
target_link_libraries(carry_commands PUBLIC carry::experiments ${CMAKE_DL_LIBS})
file(RELATIVE_PATH carry_module_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/carry)
target_compile_definitions(carry_commands PRIVATE CARRY_MODULE_DIR="${carry_module_dir}")

add_library(carry_viewer
  app/course_edits.cpp
  app/live_values.cpp
  app/robot_readout.cpp
  app/view_camera.cpp
  app/view_overlay.cpp
  app/view_panels.cpp
  app/view_recording.cpp
  app/view_report.cpp
  app/viewer.cpp
  app/viewer_edits.cpp
  app/viewer_input.cpp
)
target_link_libraries(carry_viewer PUBLIC carry::video carry::experiments PRIVATE carry::video_library carry::window)

# Both halves linked in, for the tests and benchmarks that call them directly.
add_library(carry_app INTERFACE)
add_library(carry::app ALIAS carry_app)
target_link_libraries(carry_app INTERFACE carry_commands carry_viewer)

add_library(carry_drawing_module MODULE app/drawing_module_entry.cpp)
target_link_libraries(carry_drawing_module PRIVATE carry_viewer carry::drawing)
# Its copies of carry's libraries stay its own: only the entry points are exported.
target_link_options(carry_drawing_module PRIVATE -Wl,--exclude-libs,ALL -Wl,-Bsymbolic)
set_target_properties(carry_drawing_module PROPERTIES PREFIX "" OUTPUT_NAME carry_drawing
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS carry_drawing_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/carry COMPONENT video)

add_executable(carry app/carry_main.cpp)
target_link_libraries(carry PRIVATE carry_commands CLI11::CLI11)
# Every symbol bound at start (its 14 libraries: no start-up cost measured), so that a sweep's
# workers, forked from it, do not each bind the ones the parent never called (6 % of a short run).
target_link_options(carry PRIVATE -Wl,-z,now)
add_dependencies(carry carry_drawing_module)
set_target_properties(carry PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS carry RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT video)

# Python (python/): an application layer beside the CLI, on the same API.
if(CARRY_BUILD_PYTHON)
  add_subdirectory(python)
endif()
