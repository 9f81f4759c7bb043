#pragma once
// The avoidance law "vortex": the FIRAS force (repulsive_term.h) plus a tangential
// part of `tangential` times its magnitude, turned 90 degrees towards one side S and
// weighted by how far ahead the sensed point lies (a point beside the robot adds
// none), so that an obstacle ahead moves the team sideways instead of stopping it
// in the potential's local minimum.
//
// Why the team agrees without communication: S is the side of the goal line the
// robot is on, from its own odometry (the same for every robot under translation),
// with a band of +-kBand around the line inside which the last side is kept; it
// starts at the right. A robot never turns against its teammates because it saw an
// obstacle at another bearing.

#include "agents/avoidance_law.h"
#include "agents/repulsive_term.h"

namespace carry::agents {

class VortexLaw : public AvoidanceLaw {
 public:
  enum Mode { Free = 0, Left = 1, Right = 2 };
  static constexpr double kBand = 0.1;  // [m] around the goal line

  /// FIRAS's keys (repulsive_term.h) and tangential.
  static const ParamTable& table();
  /// `params` holds every key of table(), checked (the registry's).
  explicit VortexLaw(const Params& params) { set_params(params); }
  std::unique_ptr<AvoidanceLaw> clone() const override { return std::make_unique<VortexLaw>(*this); }
  AvoidanceCommand act(const AvoidanceInput& in) override;
  void set_params(const Params& params) override;
  const char* mode_name(int mode) const override;

 private:
  FirasGains firas_;
  double tangential_ = 1.0;
  double side_ = -1.0;  // S: +1 passes obstacles to the left, -1 to the right
};

}  // namespace carry::agents
