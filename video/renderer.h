#pragma once
// Draws a SceneView into a frame: the floor with a metre grid and scale bar, the
// desired line, the trail of the centre of mass, the payload, each robot in its
// own colour with its force arrow, the payload's velocity arrow, a HUD, and strip
// charts that fill as the run goes (the paper's Figs. 4-5). The same renderer
// serves the MP4 writer and the interactive window.

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "video/camera.h"
#include "video/frame_limits.h"
#include "video/scene.h"

namespace carry::video {

struct RenderOptions {
  cv::Size size{1280, 720};    ///< frame size [px]; at least 320 x 240
  bool follow = false;         ///< camera centred on the payload instead of framing the run
  double follow_width = 8.0;   ///< floor shown across the world view when following [m]
  bool charts = true;          ///< strip charts on the right
  /// Each robot's rays drawn in full, from the robot to the hit; false: the hit points only
  /// (a clutter course's 6 x 144 rays would hide the team).
  bool full_rays = false;
  double typical_force = 0.2;  ///< a force drawn as a 35 px arrow [N]
  int bottom_reserved = 0;     ///< pixels kept free at the bottom of the world view (the window's status line)
};

class Renderer {
 public:
  /// lo, hi: the box of floor the run covers (the whole-run camera frames it);
  /// duration: the charts' time axis [s]; robots: team size.
  Renderer(const RenderOptions& options, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
           double duration, int robots);

  /// Records the scene (trail, charts) and draws it into `frame` (resized as needed).
  void draw(const SceneView& scene, cv::Mat& frame);

  /// The camera of the last frame drawn.
  const Camera& camera() const { return camera_; }
  /// The window's controls: zoom and pan, follow, charts (the view keeps its centre and scale).
  void set_camera(const Eigen::Vector2d& center, double scale);
  void set_follow(bool follow) { options_.follow = follow; }
  void set_full_rays(bool full) { options_.full_rays = full; }
  void set_charts(bool charts);
  /// Frames of another size from the next one on (a resized window); at least 320 x 240.
  void set_size(const cv::Size& size);
  const RenderOptions& options() const { return options_; }
  /// The HUD's lines as drawn in the last frame (what a user reads there).
  const std::vector<std::string>& hud_text() const { return hud_text_; }

 private:
  void record(const SceneView& scene);
  void draw_floor(cv::Mat& img) const;
  void draw_scale_bar(cv::Mat& img) const;
  void draw_world(cv::Mat& img, const SceneView& scene) const;
  void draw_hud(cv::Mat& img, const SceneView& scene) const;
  void draw_force(cv::Mat& view, const cv::Point& at, const Eigen::Vector2d& pixels, const cv::Scalar& colour,
                  int thickness) const;
  void draw_avoidance_mode(cv::Mat& view, const RobotView& robot, const cv::Point& at, int radius,
                           const SceneView& scene) const;
  void draw_charts(cv::Mat& img, const cv::Rect& area) const;

  RenderOptions options_;
  Camera camera_;
  double duration_;
  int robots_;
  // History, one entry per drawn frame.
  std::vector<Eigen::Vector2d> trail_;
  std::vector<double> t_, sx_, sy_, vx_, vy_, theta_deg_, omega_, total_error_;
  std::vector<std::string> hud_text_;
  bool run_ended_ = false;  // the last frame drawn is the run's last state
  bool goal_line_frame_ = false;  // sigma and s are per goal line (a planned route)
  std::vector<std::vector<double>> robot_error_;  // per robot: |a_if^ - a_if| [N]
};

/// The world view's viewport within a frame of `size` (left part when charts are on).
cv::Rect world_viewport(const cv::Size& size, bool charts);

}  // namespace carry::video
