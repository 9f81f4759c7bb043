#pragma once
// The laws' parameters as Markdown tables, from the tables the registered laws declare:
// what `carry laws` prints and what docs/scenarios.md holds between its law-table markers
// (a test compares the two, so the docs cannot drift from the code).

#include <string>

namespace carry::sandbox {

/// One table per control law (laws with the same parameters share one), one per avoidance
/// law and one per sensor block (sensor_keys.h): key path, default, range, unit, meaning.
std::string law_tables_markdown();

}  // namespace carry::sandbox
