#include "sandbox/model/sensor_loader.h"

#include "sandbox/model/engine_limits.h"
#include "sandbox/model/param_blocks.h"
#include "sandbox/model/sensor_keys.h"

namespace carry::sandbox {

VelocitySensorDef read_velocity_sensor(Section sec, VelocitySensorDef d) {
  d.noise = sec.number("noise", d.noise, limits::between(0.0, 100.0));
  d.bias = sec.vec2("bias", d.bias, limits::between(-100.0, 100.0));
  d.quantization = sec.number("quantization", d.quantization, limits::between(0.0, 100.0));
  d.delay = sec.integer("delay", d.delay, 0, 10000);
  d.scale_error = sec.number("scale_error", d.scale_error, limits::between(0.0, 0.5));
  sec.finish();
  return d;
}

void read_sensing(Section sec, bool avoidance, SensingDef& d) {
  // The range scan is on with avoidance, or when the section gives its keys (or none:
  // `sensing: {}`); a section of other sensors' blocks alone leaves it off.
  bool scan = avoidance || (sec.yaml().IsDefined() && !sec.yaml().IsScalar() && sec.yaml().size() == 0) ||
              (sec.yaml().IsDefined() && sec.yaml().IsNull());
  for (const auto& spec : range_ring_keys()) scan = scan || sec.has(spec.key);
  d.enabled = scan;
  for (const auto& name : sensor_block_names()) {
    const bool given = sec.has(name);
    Section block = sec.section(name);
    if (!given) continue;
    const auto& table = sensor_keys(name);
    d.blocks[name] = read_params(block, table, d.block(name));
    block.finish("the sensor '" + name + "' takes " + agents::param_keys(table));
  }
  // Over the values so far: a --set of one key keeps the others.
  d.sensor = range_ring_def(read_params(sec, range_ring_keys(), range_ring_params(d.sensor)));
  sec.finish();
}

}  // namespace carry::sandbox
