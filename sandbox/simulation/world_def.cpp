#include "sandbox/simulation/world_def.h"

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

WorldDef world_def(const Scenario& s) {
  WorldDef d;
  d.payload = s.payload;
  d.robots = s.robots;
  d.floor = s.floor;
  d.obstacles = s.course.obstacles;
  d.rays_cast = s.sensing.enabled;
  d.dt = s.simulation.dt;
  d.attachment = s.simulation.attachment;
  d.velocity_iterations = s.simulation.velocity_iterations;
  d.position_iterations = s.simulation.position_iterations;
  return d;
}

}  // namespace carry::sandbox
