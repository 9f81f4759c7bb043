#pragma once
// The agents of a team stepped as one batch, where each is plain: a law of
// composite_law.h (the paper's eq. (3) with eqs. (17)-(22), or an ablation), the same one
// for every robot (their gains may differ), no avoidance and no goal lines. Lane i is
// robot i's TransportAgent with its law, its regressor and its filter, their state laid out
// field by field next to its teammates' (four lanes at a time: one AVX2 register where the
// processor has it, two SSE2 ones where not) instead of behind each agent's own pointers.
// Each lane computes exactly what TransportAgent::act computes from robot i's own velocity
// and last force, in the same operations and order;
// tests/agents/test_agent_batch.cpp compares them bit for bit. It changes where the state
// lives, not what any robot knows: no lane reads another's.
//
// Why: a thousand robots cost a thousand virtual call chains through scattered objects per
// tick, several times the arithmetic of eq. (3) itself (docs/performance.md).

#include <Eigen/Core>
#include <vector>

#include "agents/composite_law.h"
#include "agents/transport_agent.h"

namespace carry::agents {

class AgentBatch {
 public:
  /// Whether `agent` can be a lane: a law of composite_law.h, avoidance off, no goal lines,
  /// no steering or held integrators left from avoidance switched off mid-run, and its law
  /// not started anew (a new lambda) while the agent has been running.
  static bool takes(const TransportAgent& agent);
  /// Whether the team can be a batch: every agent taken, all with the same law.
  static bool takes(const std::vector<TransportAgent>& agents);

  /// Lanes copied from `agents`, state and all; std::invalid_argument unless takes(agents).
  explicit AgentBatch(const std::vector<TransportAgent>& agents);

  /// Robot i's readings for the next tick: own velocity and own last force. Throws
  /// std::invalid_argument with the agent's words for a non-finite one.
  void read(int i, const Eigen::Vector2d& v, const Eigen::Vector2d& last_force) {
    check(v, last_force);
    Group& p = groups_[unsigned(i) / kLanes];
    const unsigned j = unsigned(i) % kLanes;
    p.vx[j] = v.x(), p.vy[j] = v.y();
    p.fx[j] = last_force.x(), p.fy[j] = last_force.y();
    fresh_count_ += fresh_[i] ^ 1;
    fresh_[i] = 1;
  }
  /// One control tick at time t, dt after the last, of every lane given readings since its
  /// last tick; the others keep their state (a robot that let go).
  void tick(double t, double dt);
  /// What robot i's lane read for its last tick (its velocity; the agent's last reading
  /// before that when the batch was made), and the last force it was given then.
  Eigen::Vector2d velocity(int i) const { return {group(i).vx[lane(i)], group(i).vy[lane(i)]}; }
  Eigen::Vector2d last_force(int i) const { return {group(i).fx[lane(i)], group(i).fy[lane(i)]}; }
  /// Robot i's force u_i from its last tick [N].
  Eigen::Vector2d force(int i) const { return {group(i).ux[lane(i)], group(i).uy[lane(i)]}; }

  /// Writes every lane's state back into its agent (the same agents as the constructor's).
  void store(std::vector<TransportAgent>& agents) const;

  /// Whether the common tick (every lane read and started) runs on AVX2: where the processor
  /// has it and the environment does not set CARRY_NO_AVX2 (read once). The bits are the
  /// same either way; the variable is there so that the SSE2 code is tested on any machine.
  static bool uses_avx2();

  int size() const { return n_; }

 private:
  // Four lanes side by side, every field a vector of four doubles: lanes 4g ... 4g + 3 are
  // groups_[g]; a team of another size has lanes in its last group that are stepped and
  // never read.
  static constexpr int kLanes = 4;
  using Pack = double __attribute__((vector_size(8 * kLanes)));
  struct alignas(sizeof(Pack)) Group {  // by hand: without AVX, GCC aligns such vectors to 16 bytes only
    Pack vx, vy, fx, fy, ux, uy;               // readings in, forces out
    Pack dir_x, dir_y, speed;                  // the task: d, v_des(t)
    Pack odo_x, odo_y, vp_x, vp_y;             // own odometry, last velocity
    Pack k, k_i, lambda, g0, g1, g2, g3;       // the law's gains
    Pack th0, th1, th2, th3, r0, r1, r2, r3, pe;  // Theta^, its rate, e
    Pack int_x, int_y, sp_x, sp_y;             // int s, last s
    Pack q, initial, y0, y1, y2, y3, x0, x1, x2, x3;  // the regressor and its filter
    Pack a, b_prev, b_next;                    // the filter's weights for the step h_
  };
  template <class T>
  void step(Group& p, int j, bool started, const T& speed, double dt);
  void step_groups(double shared, double dt);  // the common tick: every lane started and read
  void step_groups_avx2(double shared, double dt);
  const Group& group(int i) const { return groups_[unsigned(i) / kLanes]; }
  static unsigned lane(int i) { return unsigned(i) % kLanes; }
  static void check(const Eigen::Vector2d& v, const Eigen::Vector2d& last_force);  // the agent's, detail::check_readings

  int n_ = 0;
  bool adapts_ = true;
  double tracking_ = 1.0;   // 1: the tracking term Y^T s of eq. (21), 0: without
  bool prediction_ = true;  // the prediction term w^T e of eq. (21)
  bool all_started_ = false;
  int fresh_count_ = 0;
  double h_ = -1.0;  // the step the filters' weights are for
  std::vector<Group> groups_;
  std::vector<unsigned char> fresh_, started_;  // per lane: read since the last tick; started
  std::vector<double> v_des_;
  std::vector<SpeedProfile> profiles_;  // each lane's, or one shared by all
  bool shared_profile_ = false;         // every lane's profile and v_des are the same
};

}  // namespace carry::agents
