#include "video/window.h"

#include <dlfcn.h>
#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdlib>

namespace carry::video {

namespace {
constexpr int kControlsWidth = 300;  // [px] the controls window's text panel
}

std::string Window::display_problem() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) return "no display: DISPLAY is not set (run under X11, or xvfb-run)";
  // Ask Xlib directly: Qt would abort the whole process on failure.
  void* x11 = dlopen("libX11.so.6", RTLD_LAZY | RTLD_LOCAL);
  if (!x11) return "no display: libX11 is not available";
  using Open = void* (*)(const char*);
  using Close = int (*)(void*);
  auto open = reinterpret_cast<Open>(dlsym(x11, "XOpenDisplay"));
  auto close = reinterpret_cast<Close>(dlsym(x11, "XCloseDisplay"));
  std::string problem;
  if (!open || !close) {
    problem = "no display: libX11 lacks XOpenDisplay";
  } else if (void* d = open(nullptr)) {
    close(d);
  } else {
    problem = std::string("no display: cannot open X display '") + display + "'";
  }
  dlclose(x11);
  return problem;
}

Window::Window(const std::string& title, const cv::Size& size)
    : title_(title), controls_(title + " - controls"), width_(size.width) {
  cv::namedWindow(title_, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
  cv::resizeWindow(title_, size.width, size.height);
  cv::setMouseCallback(title_, &Window::on_mouse, this);
}

Window::~Window() { cv::destroyAllWindows(); }

void Window::show(const cv::Mat& frame) { cv::imshow(title_, frame); }

KeyPress Window::wait_key(int ms) {
  const int code = cv::waitKeyEx(ms);
  KeyPress k;
  if (code < 0) return k;
  using Kind = KeyPress::Kind;
  switch (code) {  // GTK and Qt codes of the special keys
    case 65361: case 0x1000012: k.kind = Kind::Left; return k;
    case 65363: case 0x1000014: k.kind = Kind::Right; return k;
    case 65362: case 0x1000013: k.kind = Kind::Up; return k;
    case 65364: case 0x1000015: k.kind = Kind::Down; return k;
    case 0xFFFF: case 0x1000007: k.kind = Kind::Delete; return k;
    case 27: k.kind = Kind::Escape; return k;
    default: break;
  }
  const int c = code & 0xFFFF;
  if (c > 0 && c < 128) {
    k.kind = Kind::Character;
    k.character = static_cast<char>(c);
  }
  return k;
}

std::vector<MouseEvent> Window::take_mouse_events() {
  std::vector<MouseEvent> out;
  out.swap(events_);
  return out;
}

void Window::on_mouse(int event, int x, int y, int flags, void* self) {
  MouseEvent e;
  e.position = {x, y};
  switch (event) {
    case cv::EVENT_LBUTTONDOWN: e.kind = MouseEvent::Kind::LeftDown; break;
    case cv::EVENT_LBUTTONUP: e.kind = MouseEvent::Kind::LeftUp; break;
    case cv::EVENT_RBUTTONDOWN: e.kind = MouseEvent::Kind::RightDown; break;
    case cv::EVENT_MOUSEMOVE: e.kind = MouseEvent::Kind::Move; break;
    case cv::EVENT_MOUSEWHEEL: e.kind = MouseEvent::Kind::Wheel; e.wheel = cv::getMouseWheelDelta(flags); break;
    default: break;
  }
  e.left_held = flags & cv::EVENT_FLAG_LBUTTON;
  e.right_held = flags & cv::EVENT_FLAG_RBUTTON;
  static_cast<Window*>(self)->events_.push_back(e);
}

void Window::on_slider(int position, void* slider) {
  auto* s = static_cast<Slider*>(slider);
  // setTrackbarPos fires this too: placing a slider at the file's value must not write
  // the slider's rounded position back over that value.
  if (position == s->position) return;
  s->position = position;
  if (s->on_change) s->on_change(position);
}

void Window::add_slider(const std::string& name, int steps, int position, std::function<void(int)> on_change) {
  if (sliders_.empty()) {
    cv::namedWindow(controls_, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
    // Beside the main window: a 1280 px view and these 300 px fit a 1600 px screen.
    cv::moveWindow(controls_, width_ + 4, 0);
    set_controls_text({"sliders: drag to change live"});
  }
  sliders_.push_back(std::make_unique<Slider>(Slider{std::move(on_change), position}));
  cv::createTrackbar(name, controls_, nullptr, steps, &Window::on_slider, sliders_.back().get());
  cv::setTrackbarPos(name, controls_, position);
}

void Window::set_controls_text(const std::vector<std::string>& lines) {
  if (lines == controls_text_) return;
  controls_text_ = lines;
  cv::Mat img(12 + 18 * static_cast<int>(lines.size()), kControlsWidth, CV_8UC3, cv::Scalar(245, 245, 245));
  for (std::size_t i = 0; i < lines.size(); ++i)
    cv::putText(img, lines[i], {6, 20 + 18 * static_cast<int>(i)}, cv::FONT_HERSHEY_SIMPLEX, 0.42,
                cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  cv::imshow(controls_, img);
}

bool Window::open() const {
  try {
    return cv::getWindowProperty(title_, cv::WND_PROP_VISIBLE) >= 1.0;
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace carry::video
