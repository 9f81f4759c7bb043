#pragma once
// The laws' parameters as Markdown tables, from the tables the registered laws declare:
// what `carry laws` prints and what docs/scenarios.md holds between its law-table markers
// (a test compares the two, so the docs cannot drift from the code); and a key's unit.

#include <string>

namespace carry::sandbox {

/// One table per control law (laws with the same parameters share one), one per avoidance
/// law and one per sensor block (sensor_keys.h): key path, default, range, unit, meaning.
std::string law_tables_markdown();

/// The unit a law or sensor table declares for a key path ("controller.k" -> "N s/m",
/// "avoidance.gap.lookahead" -> "m", "sensing.heading.noise_deg" -> "deg"): a plot's axis
/// label. "" for a pure number, a key no table declares, or control laws that disagree.
std::string key_unit(const std::string& path);

}  // namespace carry::sandbox
