// What the renderer draws, checked on the frame's pixels: a wound-up force is cut and
// stays on the frame, friction patches are tinted inside their outline, a failed robot
// is marked, and the scale bar is drawn above an obstacle; the paper's figures and the
// plan's map drawn by cairo.

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <tuple>

#include "test_support.h"
#include "video/figures.h"
#include "video/palette.h"
#include "video/renderer.h"

using namespace carry::video;

namespace {

// One robot at the origin on a 2 x 1 m payload, the camera 40 px/m on it.
SceneView one_robot(const Eigen::Vector2d& force) {
  SceneView sc;
  sc.payload_size = {2.0, 1.0};
  sc.payload_center = {0.0, 0.0};
  sc.com = {0.0, 0.0};
  sc.robots.resize(1);
  sc.robots[0].position = {1.0, 0.0};
  sc.robots[0].force = force;
  return sc;
}

Renderer renderer() {
  RenderOptions o;
  o.size = {1280, 720};
  o.typical_force = 0.2;
  o.charts = false;
  Renderer r(o, {-5, -5}, {5, 5}, 100.0, 1);
  r.set_camera({0, 0}, 40.0);
  return r;
}

cv::Mat mask_of(const cv::Mat& frame, const cv::Scalar& colour, int tolerance = 12) {
  cv::Mat m;
  cv::inRange(frame, colour - cv::Scalar::all(tolerance), colour + cv::Scalar::all(tolerance), m);
  return m;
}

}  // namespace

TEST_CASE("video: a wound-up force arrow is cut at four typical lengths and stays on the frame", "[video][renderer]") {
  Renderer r = renderer();
  cv::Mat frame;
  r.draw(one_robot({50.0, 0.0}), frame);  // 250 typical forces: 8750 px uncut
  const cv::Point robot(int(std::lround(r.camera().to_pixel({1.0, 0.0}).x)),
                        int(std::lround(r.camera().to_pixel({1.0, 0.0}).y)));
  const cv::Mat m = mask_of(frame, palette::robot(0));
  int farthest = 0, count = 0;
  // Along the arrow's line (the legend's sample arrow, bottom right, is the same colour).
  for (int y = robot.y - 12; y <= robot.y + 12; ++y)
    for (int x = 0; x < m.cols; ++x)
      if (m.at<unsigned char>(y, x)) {
        ++count;
        farthest = std::max(farthest, static_cast<int>(std::hypot(x - robot.x, y - robot.y)));
      }
  INFO(count << " arrow pixels, the farthest " << farthest << " px from the robot");
  CHECK(count > 100);
  CHECK(farthest > 4 * 35 - 5);   // drawn to the cut
  CHECK(farthest <= 4 * 35 + 10); // and no farther (the bar is 6 px either side)
}

TEST_CASE("video: friction patches are tinted inside their outline and a failed robot is marked", "[video][renderer]") {
  Renderer r = renderer();
  SceneView sc = one_robot({0.1, 0.0});
  auto patches = std::make_shared<std::vector<PatchView>>();
  patches->push_back({{{-6, 2}, {-2, 2}, {-2, 6}, {-6, 6}}, 0.2, 0.3});
  sc.patches = patches;
  sc.robots[0].failure = "stopped";
  cv::Mat frame;
  r.draw(sc, frame);
  auto px = [&](double x, double y) {
    const cv::Point2d p = r.camera().to_pixel({x, y});
    return frame.at<cv::Vec3b>(int(std::lround(p.y)), int(std::lround(p.x)));
  };
  const cv::Vec3b inside = px(-5.5, 2.5), outside = px(-1.5, -2.5);
  INFO("inside " << inside << ", outside " << outside);
  // Inside: the floor blended with the patch colour (45 %); outside: the bare floor.
  const cv::Scalar bg = palette::kBackground, tint = palette::kPatch;
  for (int c = 0; c < 3; ++c) {
    CHECK(std::abs(inside[c] - (0.45 * tint[c] + 0.55 * bg[c])) < 4);
    CHECK(std::abs(outside[c] - bg[c]) < 4);
  }
  // The failed robot's cross: dark pixels on the robot's disc, absent without a failure.
  const cv::Point2d c = r.camera().to_pixel({1.0, 0.0});
  const cv::Rect disc(int(c.x) - 4, int(c.y) - 4, 9, 9);
  const int dark = cv::countNonZero(mask_of(frame(disc), palette::kFailed, 25));
  sc.robots[0].failure.clear();
  cv::Mat plain;
  renderer().draw(sc, plain);
  const int dark_plain = cv::countNonZero(mask_of(plain(disc), palette::kFailed, 25));
  INFO(dark << " dark pixels with the failure, " << dark_plain << " without");
  CHECK(dark > dark_plain + 5);
}

TEST_CASE("video: a ray is drawn as its hit point, and in full with full_rays", "[video][renderer]") {
  // The robot at (1, 0) m sees a point at (4, 0) m, 120 px to its right.
  SceneView sc = one_robot({0.0, 0.0});
  sc.robots[0].ray_hits.push_back({Eigen::Vector2d(4.0, 0.0)});
  const auto count_between = [](Renderer& r, const SceneView& scene) {
    cv::Mat frame;
    r.draw(scene, frame);
    const cv::Point2d a = r.camera().to_pixel({1.6, 0.0}), b = r.camera().to_pixel({3.6, 0.0});
    const cv::Mat m = mask_of(frame, palette::robot(0));
    int on = 0;  // the robot's colour on the segment between its disc and the hit's dot
    for (int x = int(a.x); x <= int(b.x); ++x) on += m.at<unsigned char>(int(std::lround(a.y)), x) != 0;
    const cv::Point2d hit = r.camera().to_pixel({4.0, 0.0});
    return std::make_pair(on, m.at<unsigned char>(int(std::lround(hit.y)), int(std::lround(hit.x))) != 0);
  };
  Renderer points = renderer();
  const auto [line_px, dot] = count_between(points, sc);
  CHECK(line_px == 0);
  CHECK(dot);
  RenderOptions o;
  o.size = {1280, 720};
  o.typical_force = 0.2;
  o.charts = false;
  o.full_rays = true;
  Renderer full(o, {-5, -5}, {5, 5}, 100.0, 1);
  full.set_camera({0, 0}, 40.0);
  const auto [full_px, full_dot] = count_between(full, sc);
  CHECK(full_px > 30);  // of 80 px of line (its antialiased pixels off the colour are not counted)
  CHECK(full_dot);
}

TEST_CASE("video: the selected robot's whole ring is drawn, its misses faint, the others' as hit points", "[video][renderer]") {
  // Robot 1 at (1, 0) m with one ray hitting at (2.6, -2.0) and one missing up to (3.1, 2.1),
  // near its 3 m reach (both across the grid's lines, which are in the grid's colour too, and
  // off the desired line); robot 2 at (-1, 0) m sees (-2.6, -2.0). Robot 1 selected: both its rays are lines
  // (the hit in its colour, the miss in the grid's), robot 2 keeps its dot without a line.
  SceneView sc = one_robot({0.0, 0.0});
  sc.robots.push_back(sc.robots[0]);
  sc.robots[1].position = {-1.0, 0.0};
  sc.robots[0].sensor_range = sc.robots[1].sensor_range = 3.0;
  sc.robots[0].ray_hits = {{Eigen::Vector2d(2.6, -2.0)}};
  sc.robots[1].ray_hits = {{Eigen::Vector2d(-2.6, -2.0)}};
  sc.robots[0].rays = {{Eigen::Vector2d(2.6, -2.0), true}, {Eigen::Vector2d(3.1, 2.1), false}};
  sc.selected_robot = 0;
  RenderOptions o;
  o.size = {1280, 720};
  o.charts = false;
  Renderer r(o, {-5, -5}, {5, 5}, 100.0, 2);
  r.set_camera({0, 0}, 40.0);
  cv::Mat frame;
  r.draw(sc, frame);
  const auto px = [&](const Eigen::Vector2d& w) {
    const cv::Point2d p = r.camera().to_pixel(w);
    return cv::Point(int(std::lround(p.x)), int(std::lround(p.y)));
  };
  const auto on_segment = [&](const cv::Mat& mask, Eigen::Vector2d a, Eigen::Vector2d b) {  // fraction of 51 samples in the mask
    int on = 0, n = 0;
    for (double t = 0.0; t <= 1.0; t += 0.02, ++n) on += mask.at<unsigned char>(px(a + t * (b - a))) != 0;
    return double(on) / n;
  };
  const cv::Mat own = mask_of(frame, palette::robot(0)), other = mask_of(frame, palette::robot(1)),
                grid = mask_of(frame, palette::kGrid, 3);
  CHECK(on_segment(own, {1.3, -0.375}, {2.3, -1.625}) > 0.4);  // its hit, as a line (antialiased: not every sample in the colour)
  CHECK(on_segment(grid, {1.5, 0.5}, {2.9, 1.9}) > 0.8);   // its miss, faint, to its reach
  CHECK(on_segment(other, {-1.3, -0.375}, {-2.3, -1.625}) == 0.0);  // robot 2: no line,
  CHECK(other.at<unsigned char>(px({-2.6, -2.0})) != 0);             // its hit point
  sc.selected_robot = -1;  // nobody picked: no ring
  r.draw(sc, frame);
  CHECK(on_segment(mask_of(frame, palette::kGrid, 3), {1.5, 0.5}, {2.9, 1.9}) < 0.3);
}

TEST_CASE("video: the charts' time axis grows with the run and draws float noise flat", "[video][renderer]") {
  // Through the pixels: the omega chart of a run whose omega is 1e-9 rad/s has its
  // trace on one row (flat), not spread over the chart as noise would be.
  RenderOptions o;
  o.size = {1280, 720};
  Renderer r(o, {-5, -5}, {5, 5}, 300.0, 1);
  cv::Mat frame;
  for (int k = 0; k <= 100; ++k) {
    SceneView sc = one_robot({0.1, 0.0});
    sc.t = 0.5 * k;
    sc.omega = 1e-9 * std::sin(0.7 * k);
    r.draw(sc, frame);
  }
  const cv::Rect v = r.camera().viewport();
  const cv::Rect charts(v.x + v.width, 0, frame.cols - v.x - v.width, frame.rows);
  const int h = charts.height / 5;
  const cv::Rect omega(charts.x + 40, charts.y + 3 * h + 20, charts.width - 60, h - 40);  // inside its plot box
  const cv::Mat trace = mask_of(frame(omega), palette::kText, 40);
  int top = trace.rows, bottom = -1;
  for (int y = 0; y < trace.rows; ++y)
    if (cv::countNonZero(trace.row(y)) > trace.cols / 4) top = std::min(top, y), bottom = std::max(bottom, y);
  INFO("trace rows " << top << ".." << bottom);
  REQUIRE(bottom >= 0);
  CHECK(bottom - top <= 3);
}

TEST_CASE("video: carry figures writes the paper's figures as PNG, SVG and PDF", "[video][figures]") {
  const std::string out = carry::test::temp_dir("figures");
  const auto r = carry::test::run_carry("figures " + carry::test::source_path("assets/scenarios/paper_n3.yaml") +
                                        " --out " + out + " --set simulation.duration=20");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const std::string name : {"snapshots", "timeseries", "estimates"}) {
    const std::string png = carry::test::read_text(out + "/" + name + ".png");
    const std::string svg = carry::test::read_text(out + "/" + name + ".svg");
    const std::string pdf = carry::test::read_text(out + "/" + name + ".pdf");
    INFO(name);
    CHECK(png.rfind("\x89PNG", 0) == 0);
    CHECK(svg.rfind("<?xml", 0) == 0);
    CHECK(svg.find("</svg>") != std::string::npos);
    CHECK(pdf.rfind("%PDF-", 0) == 0);
    CHECK(pdf.find("%%EOF") != std::string::npos);
    CHECK(pdf.find("DejaVu") != std::string::npos);  // the font of the symbols, embedded
    // One page in three formats: 900 x 560 pt, the PNG at 2 px per pt.
    CHECK(pdf.find("MediaBox [ 0 0 900 ") != std::string::npos);
    CHECK(svg.find("width=\"900pt\"") != std::string::npos);
    const cv::Mat img = cv::imread(out + "/" + name + ".png", cv::IMREAD_COLOR);
    REQUIRE(!img.empty());
    CHECK(img.cols == 1800);
  }
  // The time series' curves are there, in their colours: sigma_x blue, sigma_y red, in the
  // PNG's pixels and as strokes of the SVG.
  const cv::Mat ts = cv::imread(out + "/timeseries.png", cv::IMREAD_COLOR);
  const auto count = [&](const cv::Scalar& bgr) {
    cv::Mat mask;
    cv::inRange(ts, bgr - cv::Scalar::all(25), bgr + cv::Scalar::all(25), mask);
    return cv::countNonZero(mask);
  };
  CHECK(ts.rows == 1120);
  CHECK(count({181, 89, 20}) > 1000);  // (0.08, 0.35, 0.71) in BGR
  CHECK(count({41, 41, 199}) > 1000);  // (0.78, 0.16, 0.16)
  const std::string svg = carry::test::read_text(out + "/timeseries.svg");
  CHECK(svg.find("stroke:rgb(8%,35%,71%)") != std::string::npos);
  CHECK(svg.find("stroke:rgb(78%,16%,16%)") != std::string::npos);
}

TEST_CASE("video: the MP4 shows the goal region, and filled once the run reaches it", "[video][mp4][goal]") {
  const std::string out = carry::test::temp_dir("goal_video");
  // paper_n3 heads along 30 degrees; a goal 1.5 m along it is reached after about 15 s.
  const auto r = carry::test::run_carry(
      "run " + carry::test::source_path("assets/scenarios/paper_n3.yaml") + " --out " + out +
      " --video " + out + "/g.mp4 --size 640x360 --speed 4 --no-charts" +
      " --set 'task.goal={position: [1.299, 0.75], tolerance: 0.5}' --set simulation.duration=60");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  cv::VideoCapture cap(out + "/g.mp4", cv::CAP_FFMPEG);
  REQUIRE(cap.isOpened());
  cv::Mat frame, first, last;
  while (cap.read(frame)) {
    if (first.empty()) first = frame.clone();
    last = frame.clone();
  }
  REQUIRE(!first.empty());
  // The ring in the goal's colour from the first frame (H.264 moves colours a little).
  const int ring_first = cv::countNonZero(mask_of(first, palette::kGoal, 30));
  // Reached: the disc is tinted, 25 % goal colour over the floor.
  cv::Scalar tint;
  for (int c = 0; c < 3; ++c) tint[c] = 0.25 * palette::kGoal[c] + 0.75 * palette::kBackground[c];
  const int tinted_first = cv::countNonZero(mask_of(first, tint, 6));
  const int tinted_last = cv::countNonZero(mask_of(last, tint, 6));
  INFO("ring pixels " << ring_first << ", tinted pixels first " << tinted_first << ", last " << tinted_last);
  CHECK(ring_first > 50);
  CHECK(tinted_last > 200);
  CHECK(tinted_last > 5 * (tinted_first + 10));
}

TEST_CASE("video: at the goal the charts' time axis ends at the run's end", "[video][mp4][goal]") {
  // Decoded from the MP4's last frame: in the sigma chart the trace reaches the plot box's
  // right edge. The run stops at the goal after about 15 s of its 60 s duration; a time
  // axis spanning the duration would end the trace a quarter of the way across.
  const std::string out = carry::test::temp_dir("axis_video");
  const auto r = carry::test::run_carry(
      "run " + carry::test::source_path("assets/scenarios/paper_n3.yaml") + " --out " + out + " --video " + out +
      "/a.mp4 --size 960x540 --speed 4 --set 'task.goal={position: [1.299, 0.75], tolerance: 0.5}'" +
      " --set simulation.duration=60");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  cv::VideoCapture cap(out + "/a.mp4", cv::CAP_FFMPEG);
  REQUIRE(cap.isOpened());
  cv::Mat frame, last;
  while (cap.read(frame)) last = frame.clone();
  REQUIRE(!last.empty());
  const cv::Rect v = world_viewport(last.size(), true);
  const int h = last.rows / 5;
  const cv::Rect cell(v.x + v.width, 20, last.cols - v.x - v.width, h - 30);  // sigma's, below its title
  // The plot box's right border: the rightmost column that is mostly its grey.
  const cv::Mat border = mask_of(last(cell), cv::Scalar(160, 160, 160), 25);
  int box_right = -1;
  for (int x = 0; x < border.cols; ++x)
    if (cv::countNonZero(border.col(x)) > border.rows / 2) box_right = x;
  // The traces: blue (x) or red (y) dominant pixels. H.264's halved chroma washes a thin
  // line's colour out, so hue is tested, not the exact colour.
  int trace_right = -1;
  const cv::Mat c = last(cell);
  for (int y = 0; y < c.rows; ++y)
    for (int x = 0; x < c.cols; ++x) {
      const cv::Vec3b p = c.at<cv::Vec3b>(y, x);  // B, G, R
      const bool blue = p[0] > std::max(p[1], p[2]) + 40, red = p[2] > std::max(p[0], p[1]) + 40;
      if (blue || red) trace_right = std::max(trace_right, x);
    }
  INFO("plot box right edge at " << box_right << " px, trace ends at " << trace_right << " px (cell width " << cell.width << ")");
  REQUIRE(box_right > cell.width / 2);
  CHECK(trace_right >= box_right - 4);
  CHECK(trace_right <= box_right + 1);
}

TEST_CASE("video: plan.png draws the map with y up: the path, an obstacle below it, the goal at its end",
          "[video][figures][plan]") {
  PlanFigureData d;
  d.title = "plan";
  d.bounds_min = {0, 0};
  d.bounds_max = {10, 5};
  d.obstacles.push_back({});
  for (int k = 0; k < 64; ++k)
    d.obstacles.back().push_back(Eigen::Vector2d(5, 1) + 0.5 * Eigen::Vector2d(std::cos(k * M_PI / 32), std::sin(k * M_PI / 32)));
  d.closed = {true};
  d.polyline = {{1, 4}, {9, 4}};
  d.goal = {9, 4};
  d.goal_tolerance = 0.3;
  const std::string path = carry::test::temp_dir("plan_png") + "/plan.png";
  write_plan_png(d, path);
  const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  REQUIRE(img.cols == 1800);
  REQUIRE(img.rows == 1080);
  // The largest connected patch of one colour (BGR of the figure's RGB; anti-aliased text
  // has stray pixels of any grey): its area, centroid and bounding box.
  const auto blob = [&](const cv::Scalar& bgr) {
    cv::Mat mask, labels, stats, centroids;
    cv::inRange(img, bgr - cv::Scalar::all(12), bgr + cv::Scalar::all(12), mask);
    const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids);
    int best = 0;
    for (int k = 1; k < n; ++k)
      if (best == 0 || stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = k;
    if (best == 0) return std::make_tuple(0.0, cv::Point2d(), cv::Rect());
    const cv::Rect box(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                       stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
    return std::make_tuple(double(stats.at<int>(best, cv::CC_STAT_AREA)),
                           cv::Point2d(centroids.at<double>(best, 0), centroids.at<double>(best, 1)), box);
  };
  const auto [path_n, path_c, path_box] = blob({184, 51, 140});  // violet (0.55, 0.20, 0.72)
  const auto [obst_n, obst_c, obst_box] = blob({120, 120, 120});  // grey (0.47, 0.47, 0.47)
  const auto [goal_n, goal_c, goal_box] = blob({61, 161, 41});    // green (0.16, 0.63, 0.24)
  REQUIRE(path_n > 1000);
  REQUIRE(obst_n > 1000);
  REQUIRE(goal_n > 100);
  // The path is a horizontal band; the obstacle's centre is halfway along it (x = 5 of 1..9)
  // and below it (y = 1 < 4: y is up); the goal ring is centred at the path's right end.
  CHECK(path_box.height < 0.05 * path_box.width);
  const double left = path_box.x, right = path_box.x + path_box.width;
  CHECK(obst_c.x == Approx(0.5 * (left + right)).margin(0.01 * (right - left)));
  CHECK(obst_c.y > path_c.y + 0.3 * (right - left));  // 3 m below, 8 m being the path's width
  CHECK(goal_c.x == Approx(right).margin(0.02 * (right - left)));
  CHECK(goal_c.y == Approx(path_c.y).margin(0.02 * (right - left)));
  // The obstacle to scale: its diameter of 1 m is an eighth of the path's 8 m, give or take
  // the path's end dots.
  CHECK(obst_box.width == Approx((right - left) / 8.0).epsilon(0.05));
  CHECK(obst_box.height == Approx(obst_box.width).epsilon(0.02));
}

TEST_CASE("video: a renderer set to another size draws frames of it, the camera's centre and scale kept",
          "[video][renderer]") {
  Renderer r = renderer();
  SceneView sc = one_robot({0.0, 0.0});
  cv::Mat frame;
  r.draw(sc, frame);
  REQUIRE(frame.size() == cv::Size(1280, 720));
  r.set_size({640, 480});
  r.draw(sc, frame);
  CHECK(frame.size() == cv::Size(640, 480));
  CHECK(r.camera().scale() == 40.0);
  // The robot at (1, 0) m, 40 px right of the view's centre, is drawn there in the new frame.
  const cv::Point2d at = r.camera().to_pixel({1.0, 0.0});
  CHECK(at.x == Approx(320.0 + 40.0));
  CHECK(at.y == Approx(240.0));
  CHECK(cv::countNonZero(mask_of(frame, palette::robot(0))(cv::Rect(int(at.x) - 3, int(at.y) - 3, 7, 7))) > 0);
  CHECK_THROWS_AS(r.set_size({319, 480}), std::invalid_argument);
}
