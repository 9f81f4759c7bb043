// The camera transform and the plot's tick arithmetic.

#include <catch2/catch.hpp>

#include "video/camera.h"
#include "video/plot.h"

using namespace carry::video;
using Catch::Matchers::WithinAbs;

TEST_CASE("video: camera maps world to pixels with y up and back", "[video][camera]") {
  const Camera cam(cv::Rect(100, 50, 400, 300), {2.0, 1.0}, 50.0);
  const cv::Point2d c = cam.to_pixel({2.0, 1.0});
  CHECK_THAT(c.x, WithinAbs(300.0, 1e-12));
  CHECK_THAT(c.y, WithinAbs(200.0, 1e-12));
  const cv::Point2d p = cam.to_pixel({3.0, 2.0});  // 1 m right and up: +50 px x, -50 px y
  CHECK_THAT(p.x, WithinAbs(350.0, 1e-12));
  CHECK_THAT(p.y, WithinAbs(150.0, 1e-12));
  const Eigen::Vector2d back = cam.to_world(p);
  CHECK_THAT(back.x(), WithinAbs(3.0, 1e-12));
  CHECK_THAT(back.y(), WithinAbs(2.0, 1e-12));
}

TEST_CASE("video: a framing camera shows the whole box with its margin", "[video][camera]") {
  const cv::Rect v(0, 0, 800, 600);
  const Camera cam = Camera::framing(v, {-1.0, 0.0}, {29.0, 15.0}, 1.0);
  for (const Eigen::Vector2d& w : {Eigen::Vector2d(-2.0, -1.0), Eigen::Vector2d(30.0, 16.0)}) {
    const cv::Point2d p = cam.to_pixel(w);
    CHECK(p.x >= -1e-9);
    CHECK(p.x <= 800 + 1e-9);
    CHECK(p.y >= -1e-9);
    CHECK(p.y <= 600 + 1e-9);
  }
  CHECK_THAT(cam.scale(), WithinAbs(800.0 / 32.0, 1e-12));  // width-limited: 30 m + 2 m of margin
}

TEST_CASE("video: nice tick steps are 1, 2 or 5 times a power of ten", "[video][plot]") {
  CHECK(nice_step(10.0, 5) == 2.0);
  CHECK(nice_step(300.0, 6) == 50.0);
  CHECK_THAT(nice_step(0.004, 4), WithinAbs(0.001, 1e-15));
  CHECK(tick_label(0.0, 0.5) == "0");
  CHECK(tick_label(-0.25, 0.05) == "-0.25");
  CHECK(tick_label(150.0, 50.0) == "150");
}
