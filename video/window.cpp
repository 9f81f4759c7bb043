#include "video/window.h"

#include "video/frame_limits.h"

#define GL_GLEXT_PROTOTYPES  // framebuffer objects (GL 3.0), exported by libGL
#include <GLFW/glfw3.h>
#include <GL/glext.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

namespace carry::video {

namespace {

// GLFW reports errors through a callback; the last one says why a window could not be made.
std::string& last_glfw_error() {
  static std::string e;
  return e;
}
void on_glfw_error(int, const char* text) { last_glfw_error() = text; }

Window* self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

const cv::Size kMinScene(kMinFrameWidth, kMinFrameHeight);

// A texture and a framebuffer that draws into it (or reads from it).
GLuint make_target(GLuint& texture, int width, int height) {
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, nullptr);
  GLuint framebuffer = 0;
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  const GLenum complete = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (complete != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteFramebuffers(1, &framebuffer);  // the texture is the caller's to delete
    throw WindowError("the OpenGL context cannot draw into or read from a texture");
  }
  return framebuffer;
}

// Everything ImGui's backend draws from, in order; false when something is drawn left of
// `column_x` (a tooltip over the scene, a popup wider than the column). Vertices, not clip
// rectangles, tell: a top-level window's first clip rectangle is the whole display. A pixel
// of antialiased fringe left of the column's edge is let go.
bool draw_data_bytes(const ImDrawData& d, float column_x, std::vector<char>& out) {
  out.clear();
  const auto put = [&out](const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    out.insert(out.end(), c, c + n);
  };
  for (int l = 0; l < d.CmdListsCount; ++l) {
    const ImDrawList& list = *d.CmdLists[l];
    for (const ImDrawVert& v : list.VtxBuffer)
      if (v.pos.x < column_x - 1.0f) return false;
    for (const ImDrawCmd& c : list.CmdBuffer) {
      put(&c.ClipRect, sizeof c.ClipRect);
      put(&c.TextureId, sizeof c.TextureId);
      put(&c.VtxOffset, sizeof c.VtxOffset);
      put(&c.IdxOffset, sizeof c.IdxOffset);
      put(&c.ElemCount, sizeof c.ElemCount);
    }
    put(list.VtxBuffer.Data, list.VtxBuffer.size_in_bytes());
    put(list.IdxBuffer.Data, list.IdxBuffer.size_in_bytes());
  }
  return true;
}

}  // namespace

std::string Window::display_problem() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return "no display: DISPLAY is not set (run under X11, or xvfb-run)";
  // Nothing more is asked here: a connection opened and closed to see whether the server
  // answers would be its last client, and an X server resets when its last client leaves,
  // refusing the window's own connection a moment later (1 start in 5 under load, 2026-12-21).
  return "";
}

Window::Window(const std::string& title, const cv::Size& scene, int panel_width)
    : scene_(scene), panel_width_(panel_width) {
  glfwSetErrorCallback(&on_glfw_error);
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    throw WindowError("no display: cannot open X display '" + std::string(display ? display : "") + "' (GLFW: " +
                      last_glfw_error() + ")");
  }
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);  // the scene is drawn again at the new size, pixel for pixel
  window_ = glfwCreateWindow(scene.width + panel_width, scene.height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = last_glfw_error();
    glfwTerminate();
    throw WindowError("cannot make an OpenGL window: " + why);
  }
  glfwMakeContextCurrent(window_);
  glfwSetWindowSizeLimits(window_, kMinScene.width + panel_width, kMinScene.height, GLFW_DONT_CARE, GLFW_DONT_CARE);
  glfwSwapInterval(1);  // a real display's refresh; Xvfb has none and draws as fast as it can
  glfwSetWindowUserPointer(window_, this);
  // Ours, each passing the event on to ImGui's backend (installed without its own callbacks),
  // so that a key released in the frame it was pressed reaches ImGui a frame later.
  glfwSetKeyCallback(window_, &Window::on_key);
  glfwSetCharCallback(window_, &Window::on_char);
  glfwSetMouseButtonCallback(window_, &Window::on_button);
  glfwSetCursorPosCallback(window_, &Window::on_cursor);
  glfwSetScrollCallback(window_, &Window::on_scroll);
  glfwSetCursorEnterCallback(window_, &ImGui_ImplGlfw_CursorEnterCallback);
  glfwSetWindowFocusCallback(window_, &ImGui_ImplGlfw_WindowFocusCallback);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is the program's, not a file's in the working folder
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window_, false);
  try {  // no destructor runs for a constructor that throws: release() undoes what was made
    if (!ImGui_ImplOpenGL3_Init()) throw WindowError("the OpenGL context cannot run Dear ImGui's OpenGL 3 backend");
    imgui_gl3_ = true;
    make_targets();
  } catch (...) {
    release();
    throw;
  }
}

cv::Size Window::scene_size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {std::max(kMinScene.width, w - panel_width_), std::max(kMinScene.height, h)};
}

void Window::make_targets() {
  // The scene goes to the screen as a copy, not as a textured quad: Mesa's software GL
  // copies a framebuffer blit of the same size and format row by row, where drawing the
  // quad through its shader and converting BGR on upload took half the frame (issue 29).
  framebuffer_ = make_target(texture_, scene_.width, scene_.height);
  // The panels are drawn into a window-sized target only when they change and copied from it
  // otherwise: most frames only the scene moves, and ImGui's drawing cost as much as the copy.
  panel_framebuffer_ = make_target(panel_texture_, scene_.width + panel_width_, scene_.height);
  upload_.create(scene_.height, scene_.width, CV_8UC4);
  panel_cached_ = false;
}

void Window::delete_targets() {
  // Deleting the name 0 is allowed and does nothing.
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteTextures(1, &texture_);
  glDeleteFramebuffers(1, &panel_framebuffer_);
  glDeleteTextures(1, &panel_texture_);
  framebuffer_ = texture_ = panel_framebuffer_ = panel_texture_ = 0;
}

void Window::resize_targets(const cv::Size& scene) {
  delete_targets();
  scene_ = scene;
  make_targets();
}

Window::~Window() { release(); }

void Window::release() {
  delete_targets();
  if (imgui_gl3_) ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::begin_frame() {
  pressed_.clear();
  std::vector<ImGuiEvent> last;
  last.swap(deferred_);
  for (const auto& e : last) to_imgui(e);  // before the new ones, in order
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::end_frame(const cv::Mat& scene) {
  if (scene.type() != CV_8UC3 || !scene.isContinuous() || scene.cols < kMinScene.width || scene.rows < kMinScene.height)
    throw std::invalid_argument("Window::end_frame: the scene is not a continuous 8-bit BGR frame of at least 320 x 240");
  if (scene.size() != scene_) resize_targets(scene.size());
  // BGRA, bottom row first: the layout GL stores, so that the upload is a copy too.
  for (int r = 0; r < scene_.height; ++r) cv::cvtColor(scene.row(r), upload_.row(scene_.height - 1 - r), cv::COLOR_BGR2BGRA);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, scene_.width, scene_.height, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, upload_.data);
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  glViewport(0, 0, w, h);
  // The scene at the top left; no clear, as the scene and the panel column cover the window,
  // but for the frame or two after a resize that the scene has not caught up with.
  if (w != scene_.width + panel_width_ || h != scene_.height) {
    glClearColor(0.9f, 0.9f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBlitFramebuffer(0, 0, scene_.width, scene_.height, 0, h - scene_.height, scene_.width, h, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  draw_panels(w == scene_.width + panel_width_ && h == scene_.height);
  glfwSwapBuffers(window_);
}

void Window::draw_panels(bool window_fits_scene) {
  ImGui::Render();
  ImDrawData* d = ImGui::GetDrawData();
  if (!window_fits_scene || !draw_data_bytes(*d, static_cast<float>(scene_.width), panel_now_)) {
    panel_cached_ = false;  // drawn over the scene as well (or the scene not yet resized): straight to the screen
    ImGui_ImplOpenGL3_RenderDrawData(d);
    return;
  }
  if (!panel_cached_ || panel_now_ != panel_drawn_) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, panel_framebuffer_);
    ImGui_ImplOpenGL3_RenderDrawData(d);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    panel_drawn_.swap(panel_now_);
    panel_cached_ = true;
  }
  const int x0 = scene_.width, x1 = scene_.width + panel_width_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, panel_framebuffer_);
  glBlitFramebuffer(x0, 0, x1, scene_.height, x0, 0, x1, scene_.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

std::vector<KeyPress> Window::take_keys() {
  std::vector<KeyPress> out;
  out.swap(keys_);
  return out;
}

bool Window::open() const { return !glfwWindowShouldClose(window_); }

bool Window::in_scene(const cv::Point& p) const {
  return p.x >= 0 && p.y >= 0 && p.x < scene_.width && p.y < scene_.height;
}

std::optional<cv::Point> Window::hover() const {
  if (!in_scene(cursor_) || ImGui::GetIO().WantCaptureMouse) return std::nullopt;
  return cursor_;
}

// The toolkit's events are kept as they came and sorted here, after begin_frame(): only then
// does ImGui know whether the mouse is over one of its windows (a jump from a panel to the
// scene is one event, and the flag of the frame before would still say "panel").
std::vector<MouseEvent> Window::take_mouse_events() {
  using Kind = MouseEvent::Kind;
  const bool panel = ImGui::GetIO().WantCaptureMouse;
  std::vector<MouseEvent> out;
  for (MouseEvent e : raw_) {
    const bool scene = in_scene(e.position) && !panel;
    switch (e.kind) {
      case Kind::LeftDown:
        if (!scene) continue;  // a press on a panel is the panel's
        left_ = true;
        break;
      case Kind::LeftUp:
        if (!left_) continue;  // and so is its release
        left_ = false;
        break;
      case Kind::RightDown:
        if (!scene) continue;
        right_ = true;
        break;
      case Kind::RightUp:
        if (!right_) continue;
        right_ = false;
        break;
      case Kind::Move:  // a drag that began on the scene goes on over a panel
        if (!scene && !left_ && !right_) continue;
        break;
      case Kind::Wheel:
        if (!scene) continue;
        break;
    }
    e.left_held = left_;
    e.right_held = right_;
    out.push_back(e);
  }
  raw_.clear();
  return out;
}

// Dear ImGui 1.86 reads a key as held or not once a frame: a press and release within one
// frame (a quick tap, xdotool) would never be seen. Such a release goes to ImGui a frame
// later, and every event after it with it, in order: a character typed after a Ctrl+A in the
// same frame would otherwise meet Ctrl still held, and ImGui drops characters typed with Ctrl.
void Window::to_imgui(const ImGuiEvent& e) {
  using Kind = ImGuiEvent::Kind;
  const bool tap = e.kind == Kind::Key && e.c == GLFW_RELEASE &&
                   std::find(pressed_.begin(), pressed_.end(), e.a) != pressed_.end();
  if (tap || !deferred_.empty()) {
    deferred_.push_back(e);
    return;
  }
  switch (e.kind) {
    case Kind::Key:
      if (e.c == GLFW_PRESS) pressed_.push_back(e.a);
      ImGui_ImplGlfw_KeyCallback(window_, e.a, e.b, e.c, e.d);
      break;
    case Kind::Char: ImGui_ImplGlfw_CharCallback(window_, e.codepoint); break;
    case Kind::Button: ImGui_ImplGlfw_MouseButtonCallback(window_, e.a, e.b, e.c); break;
    case Kind::Scroll: ImGui_ImplGlfw_ScrollCallback(window_, e.dx, e.dy); break;
  }
}

// Keys typing a character come through on_char (with the keyboard's layout and shift);
// here only those that type none, and Enter and Backspace, which the text entry reads.
void Window::on_key(GLFWwindow* w, int key, int scancode, int action, int mods) {
  Window& me = *self(w);
  me.to_imgui({ImGuiEvent::Kind::Key, key, scancode, action, mods});
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
  KeyPress k;
  using Kind = KeyPress::Kind;
  switch (key) {
    case GLFW_KEY_LEFT: k.kind = Kind::Left; break;
    case GLFW_KEY_RIGHT: k.kind = Kind::Right; break;
    case GLFW_KEY_UP: k.kind = Kind::Up; break;
    case GLFW_KEY_DOWN: k.kind = Kind::Down; break;
    case GLFW_KEY_DELETE: k.kind = Kind::Delete; break;
    case GLFW_KEY_ESCAPE: k.kind = Kind::Escape; break;
    case GLFW_KEY_ENTER: case GLFW_KEY_KP_ENTER: k.kind = Kind::Character, k.character = '\r'; break;
    case GLFW_KEY_BACKSPACE: k.kind = Kind::Character, k.character = '\b'; break;
    default: return;
  }
  me.keys_.push_back(k);
}

void Window::on_char(GLFWwindow* w, unsigned int codepoint) {
  ImGuiEvent e{ImGuiEvent::Kind::Char};
  e.codepoint = codepoint;
  self(w)->to_imgui(e);
  if (ImGui::GetIO().WantCaptureKeyboard || codepoint < 32 || codepoint >= 127) return;
  KeyPress k;
  k.kind = KeyPress::Kind::Character;
  k.character = static_cast<char>(codepoint);
  self(w)->keys_.push_back(k);
}

void Window::on_button(GLFWwindow* w, int button, int action, int mods) {
  Window& me = *self(w);
  me.to_imgui({ImGuiEvent::Kind::Button, button, action, mods});
  using Kind = MouseEvent::Kind;
  MouseEvent e;
  e.position = me.cursor_;
  if (button == GLFW_MOUSE_BUTTON_LEFT) e.kind = action == GLFW_PRESS ? Kind::LeftDown : Kind::LeftUp;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT) e.kind = action == GLFW_PRESS ? Kind::RightDown : Kind::RightUp;
  else return;
  me.raw_.push_back(e);
}

void Window::on_cursor(GLFWwindow* w, double x, double y) {
  Window& me = *self(w);
  me.cursor_ = {static_cast<int>(x), static_cast<int>(y)};
  MouseEvent e;
  e.kind = MouseEvent::Kind::Move;
  e.position = me.cursor_;
  me.raw_.push_back(e);
}

void Window::on_scroll(GLFWwindow* w, double dx, double dy) {
  Window& me = *self(w);
  ImGuiEvent s{ImGuiEvent::Kind::Scroll};
  s.dx = dx, s.dy = dy;
  me.to_imgui(s);
  if (dy == 0.0) return;
  MouseEvent e;
  e.kind = MouseEvent::Kind::Wheel;
  e.position = me.cursor_;
  e.wheel = dy > 0 ? 1 : -1;
  me.raw_.push_back(e);
}

}  // namespace carry::video
