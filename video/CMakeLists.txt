# Drawing, strip charts, MP4 writing (OpenCV), figures and plots (cairo), from a read-only
# SceneView; no Box2D, no sandbox/ headers.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)

find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED cairo)  # the paper figures (PNG, SVG, PDF) and the sweep plots (PNG, SVG)

add_library(carry_video
  camera.cpp
  cairo_page.cpp
  figures.cpp
  mp4_writer.cpp
  palette.cpp
  plot.cpp
  hud_text.cpp
  renderer.cpp
  sweep_plots.cpp
  plan_figure.cpp
  window.cpp
)
add_library(carry::video_library ALIAS carry_video)
target_link_libraries(carry_video PUBLIC opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio opencv_highgui Eigen3::Eigen ${CMAKE_DL_LIBS})
# Its headers hold cv:: types and stay private; the plain data that the core fills
# (figure_data.h, plot_data.h, scene.h) is installed with the core (sandbox/CMakeLists.txt).
carry_library(carry_video video_library COMPONENT video)
target_include_directories(carry_video SYSTEM PRIVATE ${CAIRO_INCLUDE_DIRS})
target_link_libraries(carry_video PRIVATE ${CAIRO_LIBRARIES})
