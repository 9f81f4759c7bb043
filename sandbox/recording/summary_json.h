#pragma once
// summary.json: the Summary written through nlohmann's JSON, keys in a fixed order,
// with the quantities derived from it (norms, ratios, degrees, the real-time factor).
// Non-finite numbers are written as null, so the file always parses.

#include <nlohmann/json.hpp>

#include "sandbox/recording/summary.h"

namespace carry::sandbox {

using Json = nlohmann::ordered_json;

Json to_json(const Summary& s);

}  // namespace carry::sandbox
