#pragma once
// Reads a YAML scenario into a validated Scenario. Every rejection is an
// InputError whose message starts "FILE:LINE:COLUMN: key.path: ..." (or
// "--set key.path: ..." for a value given on the command line).

#include <string>
#include <vector>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

/// Loads `path`, applying each "key.path=value" override (value in YAML syntax)
/// before validation.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// The same from text; `name` stands in for the file name in messages.
Scenario parse_scenario(const std::string& text, const std::string& name,
                        const std::vector<std::string>& overrides = {});

}  // namespace carry::sandbox
