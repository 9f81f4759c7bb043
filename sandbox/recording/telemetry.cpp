#include "sandbox/recording/telemetry.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace carry::sandbox {

namespace {

void append(std::string& row, double x) {
  // The shortest text that reads back as the same float: Box2D's state is float,
  // so nothing is lost there; estimates keep 7 significant digits (summary.json
  // has full precision). The same bytes on every run, and far cheaper than printf.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(x));
  if (!row.empty()) row += ',';
  row.append(buf, r.ptr);
}

}  // namespace

long long TelemetryCsv::rows_every(double interval, double dt) {
  return interval > 0 ? std::max(1LL, std::llround(interval / dt)) : 1;
}

TelemetryCsv::TelemetryCsv(const std::string& path, int robots, long long rows_every)
    : path_(path), rows_every_(std::max(1LL, rows_every)) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error(path + ": cannot write telemetry: " + std::strerror(errno));
  std::string header = "t,x,y,theta,vx,vy,omega,sigma_x,sigma_y,s_x,s_y";
  for (int i = 1; i <= robots; ++i) {
    const std::string r = "r" + std::to_string(i) + "_";
    for (const char* c : {"ux", "uy", "m", "afx", "afy", "av"}) header += "," + r + c;
  }
  header += '\n';
  std::fputs(header.c_str(), file_);
  std::fflush(file_);
}

TelemetryCsv::~TelemetryCsv() { close(); }

void TelemetryCsv::close() {
  if (!file_) return;
  try {
    flush();
  } catch (const std::exception&) {
    // Called from the destructor too, which must not throw; write() reported earlier failures.
  }
  std::fclose(file_);
  file_ = nullptr;
}

void TelemetryCsv::flush() {
  if (pending_.empty()) return;
  const bool ok = std::fwrite(pending_.data(), 1, pending_.size(), file_) == pending_.size();
  pending_.clear();
  if (!ok || std::fflush(file_) != 0)
    throw std::runtime_error(path_ + ": cannot write telemetry: " + std::strerror(errno));
}

void TelemetryCsv::write(const Simulation& sim) {
  if (!file_) return;  // closed
  const World& w = sim.world();
  const Eigen::Vector2d c = w.com_position(), v = w.com_velocity();  // the double pose (world.h)
  const TrackingErrors e = sim.tracking();
  row_.clear();
  for (double x : {w.time(), c.x(), c.y(), w.payload_angle(), v.x(), v.y(),
                   w.payload_angular_velocity(), e.sigma.x(), e.sigma.y(), e.s.x(), e.s.y()})
    append(row_, x);
  for (int i = 0; i < w.robot_count(); ++i) {
    const Eigen::Vector2d& u = w.robot_force(i);
    const Eigen::Vector4d& th = sim.agents()[i].estimates();
    for (double x : {u.x(), u.y(), th(0), th(1), th(2), th(3)}) append(row_, x);
  }
  row_ += '\n';
  pending_ += row_;
  if (pending_.size() >= 64 * 1024) flush();
}

}  // namespace carry::sandbox
