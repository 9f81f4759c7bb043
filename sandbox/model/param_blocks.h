#pragma once
// The blocks of a scenario file that are made from declared tables (agents/parameters.h):
// the laws' and the sensors'. The controller block holds `kind`, `control_dt` and the
// control law's keys; the avoidance block `enabled`, `law`, `windup` and one block per law,
// `avoidance.<law>: {...}`, of which the chosen law's is used; a sensor's block is
// `sensing.<sensor>: {...}`.

#include <yaml-cpp/yaml.h>

#include "agents/controller_config.h"
#include "sandbox/model/yaml_reader.h"

namespace carry::sandbox {

/// Each key of `table` from `sec` (numbers, whole numbers, switches as declared), over
/// `base`'s values where it has the key, else the default.
agents::Params read_params(Section& sec, const agents::ParamTable& table, const agents::Params& base);
/// Every key of `table` at its value in `p` (the default where `p` lacks it).
void write_params(YAML::Emitter& e, const agents::ParamTable& table, const agents::Params& p);

/// `kind` and the chosen control law's keys into `g` (its other keys stay). A key the law
/// does not declare is an error naming the law and its keys, when `sec` is finished.
void read_control_law(Section& sec, agents::ControllerGains& g);
/// The context for finish() of a section read with read_control_law.
std::string control_law_context(const agents::ControllerGains& g);

/// The avoidance section, whole (finished here). `law` and the blocks of registered laws;
/// a law's key given outside its block is an error that says where it goes.
void read_avoidance(Section sec, agents::AvoidanceGains& a);

/// `kind` and every key of the control law, at its value.
void write_control_law(YAML::Emitter& e, const agents::ControllerGains& g);
/// `enabled`, `law`, `windup` and the blocks: the chosen law's with every key, others as given.
void write_avoidance(YAML::Emitter& e, const agents::AvoidanceGains& a);

}  // namespace carry::sandbox
