#include "sandbox/simulation/breakdown.h"

#include <cmath>

namespace carry::sandbox {

Breakdown breakdown(const World& w) {
  if (!w.com_velocity().allFinite() || !std::isfinite(w.payload_angle())) return Breakdown::Diverged;
  if (w.max_attachment_error() > kWeldFailure) return Breakdown::WeldsFailed;
  return Breakdown::None;
}

}  // namespace carry::sandbox
