#pragma once
// The factories of the three built-in sensors (each in its own file here), which the
// sensor registry holds before any other (sensor.h).

#include <memory>

#include "sandbox/simulation/robot_io.h"
#include "sandbox/simulation/sensor.h"

namespace carry::sandbox {

/// Own velocity x_i' with the noise, bias, quantization and delay of robots.velocity_sensor.
std::unique_ptr<Sensor> make_velocity_sensor(const Scenario& s, int robot);
/// Own heading from the robot's compass (sensing.heading); no heading when switched off.
std::unique_ptr<Sensor> make_heading_sensor(const Scenario& s, int robot);
/// Own ring of range rays (sensing: rays, range, noise); no rays when sensing is off.
std::unique_ptr<Sensor> make_range_scan(const Scenario& s, int robot);

/// The velocity sensor inside `s` when it is make_velocity_sensor()'s, else null: a batch of
/// plain agents reads it without the virtual call (simulation.cpp).
VelocitySensor* velocity_hardware(Sensor& s);

}  // namespace carry::sandbox
