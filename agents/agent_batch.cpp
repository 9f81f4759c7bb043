#include "agents/agent_batch.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <typeinfo>

#include "agents/checks.h"

namespace carry::agents {

namespace {

bool same_profile(const SpeedProfile& a, const SpeedProfile& b) {
  return a.kind == b.kind && a.amplitude == b.amplitude && a.period == b.period && a.phase == b.phase &&
         a.points == b.points;
}

// Four lanes in one vector; each operation is the lanes' own IEEE double operation (no
// fused multiply-add: neither the default target nor "avx2" has one), so a lane's bits are
// those of the scalar code. A field of lane j of a group, or all four.
using Pack = double __attribute__((vector_size(32)));
// Always inlined, so that no Pack crosses a call, whose ABI differs with AVX (hence -Wpsabi off).
#define CARRY_LANES_INLINE inline __attribute__((always_inline))
#pragma GCC diagnostic ignored "-Wpsabi"

template <class T>
CARRY_LANES_INLINE T splat(double x);
template <>
CARRY_LANES_INLINE double splat<double>(double x) { return x; }
template <>
CARRY_LANES_INLINE Pack splat<Pack>(double x) { return Pack{x, x, x, x}; }

template <class T>
CARRY_LANES_INLINE T get(const Pack& f, int j);
template <>
CARRY_LANES_INLINE double get<double>(const Pack& f, int j) { return f[j]; }
template <>
CARRY_LANES_INLINE Pack get<Pack>(const Pack& f, int) { return f; }
CARRY_LANES_INLINE void put(Pack& f, int j, double x) { f[j] = x; }
CARRY_LANES_INLINE void put(Pack& f, int, const Pack& x) { f = x; }

}  // namespace

bool AgentBatch::takes(const TransportAgent& a) {
  return !a.avoidance_ && a.config_.task.route.empty() && typeid(*a.law_) == typeid(CompositeLaw) &&
         a.steer_ == 0.0 && !a.frozen_ && static_cast<const CompositeLaw&>(*a.law_).started_ == a.started_ &&
         static_cast<const CompositeLaw&>(*a.law_).coulomb_bound_ == 0.0;  // the batch does not project
}

bool AgentBatch::takes(const std::vector<TransportAgent>& agents) {
  for (const auto& a : agents)
    if (!takes(a) || static_cast<const CompositeLaw&>(*a.law_).adaptation_ !=
                         static_cast<const CompositeLaw&>(*agents.front().law_).adaptation_)
      return false;
  return true;
}

AgentBatch::AgentBatch(const std::vector<TransportAgent>& agents) : n_(static_cast<int>(agents.size())) {
  if (!takes(agents)) throw std::invalid_argument("AgentBatch: every agent must be plain, with the same law");
  groups_.assign((n_ + kLanes - 1) / kLanes, Group{});
  fresh_.assign(n_, 0);
  started_.assign(n_, 0);
  shared_profile_ = true;
  all_started_ = n_ > 0;
  for (int i = 0; i < n_; ++i) {
    const TransportAgent& a = agents[i];
    const auto& law = static_cast<const CompositeLaw&>(*a.law_);
    const auto& f = law.regressor_.filter_;
    if (i == 0) {
      adapts_ = law.adapts_;
      tracking_ = law.tracking_term_ ? 1.0 : 0.0;
      prediction_ = law.prediction_term_;
      h_ = f.h_;
    }
    if (f.h_ != h_) h_ = -1.0;  // weights for different steps: made anew at the first tick
    Group& p = groups_[i / kLanes];
    const int j = i % kLanes;
    p.dir_x[j] = a.direction_.x(), p.dir_y[j] = a.direction_.y(), p.speed[j] = a.speed_;
    p.odo_x[j] = a.odometry_.x(), p.odo_y[j] = a.odometry_.y();
    p.vp_x[j] = a.v_prev_.x(), p.vp_y[j] = a.v_prev_.y();  // the law's v_prev_ is the same reading
    p.vx[j] = p.vp_x[j], p.vy[j] = p.vp_y[j];
    started_[i] = a.started_ ? 1 : 0;
    all_started_ = all_started_ && a.started_;
    p.k[j] = law.k_, p.k_i[j] = law.k_i_, p.lambda[j] = law.lambda_;
    p.g0[j] = law.gamma_(0), p.g1[j] = law.gamma_(1), p.g2[j] = law.gamma_(2), p.g3[j] = law.gamma_(3);
    p.th0[j] = law.theta_(0), p.th1[j] = law.theta_(1), p.th2[j] = law.theta_(2), p.th3[j] = law.theta_(3);
    const auto& r = law.theta_rate_;
    p.r0[j] = r(0), p.r1[j] = r(1), p.r2[j] = r(2), p.r3[j] = r(3);
    p.pe[j] = law.prediction_error_;
    p.int_x[j] = law.integral_.x(), p.int_y[j] = law.integral_.y();
    p.sp_x[j] = law.s_prev_.x(), p.sp_y[j] = law.s_prev_.y();
    p.q[j] = law.regressor_.q_, p.initial[j] = law.regressor_.initial_;
    p.y0[j] = f.y_(0), p.y1[j] = f.y_(1), p.y2[j] = f.y_(2), p.y3[j] = f.y_(3);
    p.x0[j] = f.x_prev_(0), p.x1[j] = f.x_prev_(1), p.x2[j] = f.x_prev_(2), p.x3[j] = f.x_prev_(3);
    p.a[j] = f.a_, p.b_prev[j] = f.b_prev_, p.b_next[j] = f.b_next_;
    v_des_.push_back(a.config_.task.v_des);
    profiles_.push_back(a.config_.task.profile);
    shared_profile_ = shared_profile_ && same_profile(profiles_.back(), profiles_.front()) && v_des_[i] == v_des_[0];
  }
  if (shared_profile_ && n_ > 0) profiles_.resize(1);
}

void AgentBatch::check(const Eigen::Vector2d& v, const Eigen::Vector2d& last_force) {
  detail::check_readings(v, last_force);
}

// Lane i (T = double) or lanes i and i + 1 (T = Pack): TransportAgent::act without
// avoidance and goal lines, with CompositeLaw::act, PowerRegressor::update and
// FirstOrderFilter::step inside it, each expression in the order of those files.
template <class T>
CARRY_LANES_INLINE void AgentBatch::step(Group& p, int j, bool started, const T& speed, double dt) {
  const T vx = get<T>(p.vx, j), vy = get<T>(p.vy, j);
  const T fx = get<T>(p.fx, j), fy = get<T>(p.fy, j);
  put(p.speed, j, speed);                    // v_des(t), from own clock
  const T tx = speed * get<T>(p.dir_x, j);  // target velocity v_des(t) d
  const T ty = speed * get<T>(p.dir_y, j);
  if (started) {  // own odometry, trapezoidal
    put(p.odo_x, j, get<T>(p.odo_x, j) + (0.5 * dt) * (get<T>(p.vp_x, j) + vx));
    put(p.odo_y, j, get<T>(p.odo_y, j) + (0.5 * dt) * (get<T>(p.vp_y, j) + vy));
  }
  put(p.vp_x, j, vx);
  put(p.vp_y, j, vy);

  const T sx = vx - tx, sy = vy - ty;  // s_i
  const T power = fx * vx + fy * vy;   // input power u_i^T x_i', eq. (17)
  const T speed2 = vx * vx + vy * vy;
  if (!started) {  // the regressor starts: q(0) kept for e^{-lambda t} q(0) of eq. (19)
    const T q = 0.5 * speed2;
    put(p.q, j, q);
    put(p.initial, j, q);
    for (Pack* y : {&p.y0, &p.y1, &p.y2, &p.y3}) put(*y, j, splat<T>(0.0));
    put(p.x0, j, vx), put(p.x1, j, vy), put(p.x2, j, speed2), put(p.x3, j, power);
  } else {
    if (adapts_) {  // eqs. (17)-(19): the filter's exact step over dt
      put(p.q, j, 0.5 * speed2);
      const T a = get<T>(p.a, j), bp = get<T>(p.b_prev, j), bn = get<T>(p.b_next, j);
      put(p.y0, j, a * get<T>(p.y0, j) + bp * get<T>(p.x0, j) + bn * vx);
      put(p.y1, j, a * get<T>(p.y1, j) + bp * get<T>(p.x1, j) + bn * vy);
      put(p.y2, j, a * get<T>(p.y2, j) + bp * get<T>(p.x2, j) + bn * speed2);
      put(p.y3, j, a * get<T>(p.y3, j) + bp * get<T>(p.x3, j) + bn * power);
      put(p.x0, j, vx), put(p.x1, j, vy), put(p.x2, j, speed2), put(p.x3, j, power);
      put(p.initial, j, get<T>(p.initial, j) * a);  // 0 stays 0: PowerRegressor's test is moot
    }
    put(p.int_x, j, get<T>(p.int_x, j) + (0.5 * dt) * (get<T>(p.sp_x, j) + sx));  // trapezoidal int s_i
    put(p.int_y, j, get<T>(p.int_y, j) + (0.5 * dt) * (get<T>(p.sp_y, j) + sy));
    put(p.th0, j, get<T>(p.th0, j) + dt * get<T>(p.r0, j));  // explicit Euler of eq. (21)
    put(p.th1, j, get<T>(p.th1, j) + dt * get<T>(p.r1, j));
    put(p.th2, j, get<T>(p.th2, j) + dt * get<T>(p.r2, j));
    put(p.th3, j, get<T>(p.th3, j) + dt * get<T>(p.r3, j));
  }
  put(p.sp_x, j, sx);
  put(p.sp_y, j, sy);

  // eq. (3), and the agent's zero repulsion added (-0 becomes +0 there too)
  const T k = get<T>(p.k, j), ki = get<T>(p.k_i, j);
  const T th0 = get<T>(p.th0, j), th1 = get<T>(p.th1, j), th2 = get<T>(p.th2, j), th3 = get<T>(p.th3, j);
  put(p.ux, j, (-k * sx - ki * get<T>(p.int_x, j) + th1 + th3 * vx) + 0.0);
  put(p.uy, j, (-k * sy - ki * get<T>(p.int_y, j) + th2 + th3 * vy) + 0.0);
  if (!adapts_) return;

  // eq. (20), with w_i of eq. (19)
  const T y0 = get<T>(p.y0, j), y1 = get<T>(p.y1, j), y2 = get<T>(p.y2, j);
  const T w0 = get<T>(p.q, j) - 0.5 * get<T>(p.lambda, j) * y2 - get<T>(p.initial, j);
  const T e = w0 * th0 + y0 * th1 + y1 * th2 + y2 * th3 - get<T>(p.y3, j);
  put(p.pe, j, e);

  // eq. (21)-(22): Y_i^T s_i = [0, s_x, s_y, x_i'^T s_i]
  const T pe = prediction_ ? e : splat<T>(0.0);
  const double t = tracking_;
  put(p.r0, j, -get<T>(p.g0, j) * (pe * w0));
  put(p.r1, j, -get<T>(p.g1, j) * (t * sx + pe * y0));
  put(p.r2, j, -get<T>(p.g2, j) * (t * sy + pe * y1));
  put(p.r3, j, -get<T>(p.g3, j) * (t * (vx * sx + vy * sy) + pe * y2));
}

#if defined(__x86_64__) || defined(__i386__)
#define CARRY_BATCH_AVX2 1
#endif

bool AgentBatch::uses_avx2() {
#ifdef CARRY_BATCH_AVX2
  static const bool avx2 = [] {
    __builtin_cpu_init();  // GCC's CPU table, in case this runs before the constructors that fill it
    return __builtin_cpu_supports("avx2") && !std::getenv("CARRY_NO_AVX2");
  }();
  return avx2;
#else
  return false;  // another architecture: its default target's vectors
#endif
}

// The same loop twice, compiled for two targets: AVX2 where the processor has it, else the
// default (two SSE2 operations per vector on x86-64).
void AgentBatch::step_groups(double shared, double dt) {
  for (Group& p : groups_) step<Pack>(p, 0, true, shared_profile_ ? splat<Pack>(shared) : p.speed, dt);
}
#ifdef CARRY_BATCH_AVX2
__attribute__((target("avx2"))) void AgentBatch::step_groups_avx2(double shared, double dt) {
  for (Group& p : groups_) step<Pack>(p, 0, true, shared_profile_ ? splat<Pack>(shared) : p.speed, dt);
}
#else
void AgentBatch::step_groups_avx2(double shared, double dt) { step_groups(shared, dt); }
#endif

void AgentBatch::tick(double t, double dt) {
  if (fresh_count_ == 0) return;
  bool any_started = all_started_;
  for (int i = 0; i < n_ && !any_started; ++i) any_started = fresh_[i] && started_[i];
  if (any_started) {
    detail::check_step(dt);
    if (adapts_ && dt != h_) {  // FirstOrderFilter::set_step, for every lane at once
      for (int i = 0; i < n_; ++i) {
        Group& p = groups_[i / kLanes];
        const int j = i % kLanes;
        const FilterWeights w = filter_weights(p.lambda[j], dt);
        p.a[j] = w.decay, p.b_prev[j] = w.on_previous, p.b_next[j] = w.on_next;
      }
      h_ = dt;
    }
  }
  // v_des(t): the same function of the same clock gives every lane of a shared profile the same number.
  const double shared = shared_profile_ ? profiles_.front().at(v_des_.front(), t) : 0.0;
  if (!shared_profile_)
    for (int i = 0; i < n_; ++i)
      if (fresh_[i]) groups_[i / kLanes].speed[i % kLanes] = profiles_[i].at(v_des_[i], t);

  if (fresh_count_ == n_ && all_started_) {  // the common tick: every lane, four at a time
    if (uses_avx2()) step_groups_avx2(shared, dt);
    else step_groups(shared, dt);
  } else {
    all_started_ = true;
    for (int i = 0; i < n_; ++i) {
      Group& p = groups_[i / kLanes];
      const int j = i % kLanes;
      if (fresh_[i]) step<double>(p, j, started_[i] != 0, shared_profile_ ? shared : p.speed[j], dt), started_[i] = 1;
      all_started_ = all_started_ && started_[i];
    }
  }
  std::fill(fresh_.begin(), fresh_.end(), 0);
  fresh_count_ = 0;
}

void AgentBatch::store(std::vector<TransportAgent>& agents) const {
  if (static_cast<int>(agents.size()) != n_) throw std::invalid_argument("AgentBatch: store into a team of another size");
  for (int i = 0; i < n_; ++i) {
    TransportAgent& a = agents[i];
    auto& law = static_cast<CompositeLaw&>(*a.law_);
    auto& f = law.regressor_.filter_;
    const Group& p = groups_[i / kLanes];
    const int j = i % kLanes;
    a.odometry_ = {p.odo_x[j], p.odo_y[j]};
    a.v_prev_ = law.v_prev_ = {p.vp_x[j], p.vp_y[j]};
    a.started_ = law.started_ = started_[i] != 0;
    a.speed_ = p.speed[j];
    a.target_velocity_ = a.speed_ * a.direction_;
    a.tracked_velocity_ = a.target_velocity_;
    a.repulsion_.setZero();
    a.mode_ = 0;
    a.frozen_ = false;
    law.theta_ = {p.th0[j], p.th1[j], p.th2[j], p.th3[j]};
    law.theta_rate_ = {p.r0[j], p.r1[j], p.r2[j], p.r3[j]};
    law.prediction_error_ = p.pe[j];
    law.integral_ = {p.int_x[j], p.int_y[j]};
    law.s_prev_ = {p.sp_x[j], p.sp_y[j]};
    law.regressor_.q_ = p.q[j];
    law.regressor_.initial_ = p.initial[j];
    f.y_ = {p.y0[j], p.y1[j], p.y2[j], p.y3[j]};
    f.x_prev_ = {p.x0[j], p.x1[j], p.x2[j], p.x3[j]};
    if (h_ > 0.0) f.h_ = h_, f.a_ = p.a[j], f.b_prev_ = p.b_prev[j], f.b_next_ = p.b_next[j];
  }
}

}  // namespace carry::agents
