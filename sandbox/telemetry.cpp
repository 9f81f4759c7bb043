#include "sandbox/telemetry.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace carry::sandbox {

namespace {

void append(std::string& row, double x) {
  char buf[32];
  // %.9g round-trips a float and is the same bytes on every run.
  const int n = std::snprintf(buf, sizeof buf, "%.9g", x);
  if (!row.empty()) row += ',';
  row.append(buf, n);
}

}  // namespace

TelemetryCsv::TelemetryCsv(const std::string& path, int robots) : path_(path) {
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

TelemetryCsv::~TelemetryCsv() {
  if (file_) std::fclose(file_);
}

void TelemetryCsv::write(const Simulation& sim) {
  const World& w = sim.world();
  const Eigen::Vector2d c = w.com_position(), v = w.com_velocity();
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
  if (std::fputs(row_.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw std::runtime_error(path_ + ": cannot write telemetry: " + std::strerror(errno));
}

}  // namespace carry::sandbox
