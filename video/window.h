#pragma once
// The interactive window: an OpenCV (Qt) window for the frames the renderer
// draws, a second window for the sliders, and the keys and mouse events.

#include <opencv2/core.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace carry::video {

/// A key press, translated from the toolkit's codes (GTK and Qt differ for arrows).
struct KeyPress {
  enum class Kind { None, Character, Left, Right, Up, Down, Delete, Escape };
  Kind kind = Kind::None;
  char character = 0;  ///< for Kind::Character
  bool is(char c) const { return kind == Kind::Character && character == c; }
};

/// A mouse event, translated from OpenCV's event codes and flags.
struct MouseEvent {
  enum class Kind { LeftDown, LeftUp, RightDown, Move, Wheel, Other };
  Kind kind = Kind::Other;
  cv::Point position;
  bool left_held = false, right_held = false;  ///< buttons held during a Move
  int wheel = 0;                               ///< > 0 away from the user, < 0 towards
};

class Window {
 public:
  /// "" when a display can be opened, else why not (checked without touching Qt,
  /// which aborts the process when it cannot connect).
  static std::string display_problem();

  Window(const std::string& title, const cv::Size& size);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  void show(const cv::Mat& frame);
  /// The next key, or Kind::None after `ms` milliseconds.
  KeyPress wait_key(int ms);
  std::vector<MouseEvent> take_mouse_events();
  /// A slider 0..steps in the controls window, placed at `position`; `on_change` gets the
  /// position when the user moves it (never for the placing itself).
  void add_slider(const std::string& name, int steps, int position, std::function<void(int)> on_change);
  /// Text shown in the controls window above the sliders (the values in units); redrawn
  /// only when it changes.
  void set_controls_text(const std::vector<std::string>& lines);
  /// False once the user closed the window.
  bool open() const;

 private:
  struct Slider {
    std::function<void(int)> on_change;
    int position = 0;
  };
  static void on_mouse(int event, int x, int y, int flags, void* self);
  static void on_slider(int position, void* slider);

  std::string title_, controls_;
  int width_ = 0;
  std::vector<MouseEvent> events_;
  std::vector<std::unique_ptr<Slider>> sliders_;
  std::vector<std::string> controls_text_;
};

}  // namespace carry::video
