#pragma once
// The interactive window: GLFW, OpenGL and Dear ImGui (its OpenGL 3 backend), as in Box2D's samples.
// The scene is the renderer's frame (the same pixels an MP4 gets), uploaded as a texture
// each frame and copied to the screen beside the panels; the panels are ImGui widgets the caller makes
// between begin_frame() and end_frame(). Keys and mouse events that no panel takes are
// queued for the caller, in scene pixels.

#include <opencv2/core.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

struct GLFWwindow;

namespace carry::video {

/// A key press: a typed character, or a key that types none.
struct KeyPress {
  enum class Kind { None, Character, Left, Right, Up, Down, Delete, Escape };
  Kind kind = Kind::None;
  char character = 0;  ///< for Kind::Character ('\r' for Enter, '\b' for Backspace)
  bool is(char c) const { return kind == Kind::Character && character == c; }
};

/// A mouse event over the scene, in the scene frame's pixels.
struct MouseEvent {
  enum class Kind { LeftDown, LeftUp, RightDown, RightUp, Move, Wheel };
  Kind kind = Kind::Move;
  cv::Point position;
  bool left_held = false, right_held = false;  ///< buttons held during a Move
  int wheel = 0;                               ///< > 0 away from the user, < 0 towards
};

/// No window could be made (no OpenGL context, GLFW could not start).
struct WindowError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Window {
 public:
  /// "" when there is a display to try (DISPLAY is set), else why not; a display that does not
  /// answer is reported by the constructor.
  static std::string display_problem();

  /// A window of the scene's size and a panel column of `panel_width` px right of it; the user
  /// may resize it (scene_size()). Throws WindowError when no OpenGL context can be made.
  Window(const std::string& title, const cv::Size& scene, int panel_width);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Takes the toolkit's events and starts a frame of ImGui widgets.
  void begin_frame();
  /// Draws `scene` (8-bit BGR, of scene_size() or the size before a resize) at the top left,
  /// the widgets beside it, and shows them.
  void end_frame(const cv::Mat& scene);
  /// The scene's size the window has room for now: its size less the panel column, at least
  /// 320 x 240 (the renderer's least).
  cv::Size scene_size() const;
  /// The keys and scene mouse events since the last call that no widget took.
  std::vector<KeyPress> take_keys();
  std::vector<MouseEvent> take_mouse_events();
  /// The mouse's scene pixel when it is over the scene and no panel; nothing otherwise.
  std::optional<cv::Point> hover() const;
  /// False once the user closed the window.
  bool open() const;

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_char(GLFWwindow* w, unsigned int codepoint);
  static void on_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_scroll(GLFWwindow* w, double dx, double dy);
  bool in_scene(const cv::Point& p) const;

  GLFWwindow* window_ = nullptr;
  cv::Size scene_;
  unsigned int texture_ = 0, framebuffer_ = 0;  // the scene's texture, read through a framebuffer
  int panel_width_ = 0;
  // The panel column as last drawn, and what it was drawn from: ImGui's draw lists, byte for byte.
  unsigned int panel_texture_ = 0, panel_framebuffer_ = 0;
  std::vector<char> panel_drawn_, panel_now_;
  bool panel_cached_ = false;
  bool imgui_gl3_ = false;  // Dear ImGui's OpenGL 3 backend initialised
  void draw_panels(bool window_fits_scene);  // cached only when the window is scene + column
  void make_targets();    // the scene's and the panels' textures with their framebuffers, at scene_
  void delete_targets();
  void resize_targets(const cv::Size& scene);
  void release();       // everything the constructor made, in reverse
  cv::Mat upload_;  // the scene as GL stores it
  std::vector<KeyPress> keys_;
  // Events for ImGui's backend, which Dear ImGui 1.86 reads as held-or-not once a frame.
  struct ImGuiEvent {
    enum class Kind { Key, Char, Button, Scroll } kind;
    int a = 0, b = 0, c = 0, d = 0;  // key, scancode, action, mods; button, action, mods
    double dx = 0.0, dy = 0.0;       // Scroll
    unsigned int codepoint = 0;      // Char
  };
  void to_imgui(const ImGuiEvent& e);
  std::vector<int> pressed_;  // keys ImGui saw go down in this frame
  std::vector<ImGuiEvent> deferred_;  // for the next frame, in order
  std::vector<MouseEvent> raw_;  // as the toolkit sent them
  cv::Point cursor_;
  bool left_ = false, right_ = false;  // buttons held, pressed over the scene
};

}  // namespace carry::video
