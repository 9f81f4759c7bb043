#include "sandbox/recording/telemetry.h"
#include "sandbox/recording/float_text.h"
#include "sandbox/simulation/world.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace carry::sandbox {

std::vector<std::string> telemetry_columns(int robots) {
  std::vector<std::string> c = {"t", "x", "y", "theta", "vx", "vy", "omega", "sigma_x", "sigma_y", "s_x", "s_y"};
  for (int i = 1; i <= robots; ++i) {
    const std::string r = "r" + std::to_string(i) + "_";
    for (const char* name : {"ux", "uy", "m", "afx", "afy", "av"}) c.push_back(r + name);
  }
  return c;
}

void telemetry_values(const Simulation& sim, std::vector<double>& out) {
  const World& w = sim.world();
  const Eigen::Vector2d c = w.com_position(), v = w.com_velocity();  // the double pose (world.h)
  const TrackingErrors e = sim.tracking();
  out.clear();
  out.insert(out.end(), {w.time(), c.x(), c.y(), w.payload_angle(), v.x(), v.y(), w.payload_angular_velocity(),
                         e.sigma.x(), e.sigma.y(), e.s.x(), e.s.y()});
  for (int i = 0; i < w.robot_count(); ++i) {
    const Eigen::Vector2d& u = w.robot_force(i);
    const Eigen::Vector4d& th = sim.agents()[i].estimates();
    out.insert(out.end(), {u.x(), u.y(), th(0), th(1), th(2), th(3)});
  }
}

long long TelemetryCsv::rows_every(double interval, double dt) {
  return interval > 0 ? std::max(1LL, std::llround(interval / dt)) : 1;
}

TelemetryCsv::TelemetryCsv(const std::string& path, int robots, long long rows_every)
    : path_(path), rows_every_(std::max(1LL, rows_every)) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot write telemetry: " + std::strerror(errno));
  for (const std::string& c : telemetry_columns(robots)) pending_ += (pending_.empty() ? "" : ",") + c;
  pending_ += '\n';
  flush();  // the header is not a row
  if (!error_.empty()) {
    close();
    throw std::runtime_error(error_);
  }
}

TelemetryCsv::~TelemetryCsv() { close(); }

void TelemetryCsv::close() {
  if (fd_ < 0) return;
  flush();
  ::close(fd_);
  fd_ = -1;
}

void TelemetryCsv::flush() {
  if (pending_.empty() || fd_ < 0 || !error_.empty()) {
    pending_.clear();
    pending_rows_ = 0;
    return;
  }
  std::size_t done = 0;
  while (done < pending_.size()) {
    const ssize_t n = ::write(fd_, pending_.data() + done, pending_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      // No half row behind: cut the file back to the rows written whole.
      [[maybe_unused]] const int cut = ::ftruncate(fd_, bytes_);  // the write's reason is the one to report
      error_ = path_ + ": cannot write telemetry: " + std::strerror(err) + "; it keeps the first " +
               std::to_string(rows_) + " rows";
      pending_.clear();
      pending_rows_ = 0;
      return;
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_ += static_cast<long long>(pending_.size());
  rows_ += pending_rows_;
  pending_.clear();
  pending_rows_ = 0;
}

void TelemetryCsv::write(const Simulation& sim) {
  if (fd_ < 0 || !error_.empty()) return;  // closed, or lost
  telemetry_values(sim, values_);
  // Each number as the shortest text that reads back as the same float (float_text.h): Box2D's
  // state is float, so nothing is lost there; estimates keep 7 significant digits
  // (summary.json has full precision). Written in place: room for the whole row made once,
  // the row cut back to its text.
  const std::size_t start = pending_.size();
  pending_.resize(start + values_.size() * (kFloatTextMax + 1) + kFloatTextRoom);
  char* p = pending_.data() + start;
  for (double x : values_) {
    p = shortest_float_text(p, static_cast<float>(x));
    *p++ = ',';
  }
  p[-1] = '\n';
  pending_.resize(static_cast<std::size_t>(p - pending_.data()));
  ++pending_rows_;
  if (pending_.size() >= 64 * 1024) flush();  // after a whole row only
}

}  // namespace carry::sandbox
