# Drawing, strip charts, MP4 writing (OpenCV), figures and plots (cairo), from a read-only
# SceneView; no Box2D, no sandbox/ headers.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)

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
)
add_library(carry::video_library ALIAS carry_video)
target_link_libraries(carry_video PUBLIC opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio Eigen3::Eigen ${CMAKE_DL_LIBS})
# Its headers hold cv:: types and stay private; the plain data that the core fills
# (figure_data.h, plot_data.h, scene.h) is installed with the core (sandbox/CMakeLists.txt).
carry_library(carry_video video_library COMPONENT video)
target_include_directories(carry_video SYSTEM PRIVATE ${CAIRO_INCLUDE_DIRS})
target_link_libraries(carry_video PRIVATE ${CAIRO_LIBRARIES})

# The interactive window (GLFW, OpenGL 3, Dear ImGui): only `carry view` needs it, inside the
# drawing module; it is not part of the installed package. Debian's libimgui-dev is a static
# library with the GLFW and OpenGL backends, built position-independent.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # needs libstb-dev's stb.pc
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED)
add_library(carry_window STATIC window.cpp)
add_library(carry::window ALIAS carry_window)
target_link_libraries(carry_window PUBLIC opencv_core opencv_imgproc PkgConfig::IMGUI PRIVATE PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS})
target_include_directories(carry_window PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
