#pragma once
// One run per output folder: a run's telemetry, summary, figures and video must not
// be mixed with another run's in the same --out.

#include <string>
#include <vector>

namespace carry::sandbox {

/// Throws InputError when `out_dir` holds the summary (`summary_name`) of a run of another
/// scenario file or other --set overrides, unless `force`. A rerun of the same scenario
/// with the same overrides replaces its own outputs and is allowed.
void refuse_another_run(const std::string& out_dir, const std::string& summary_name, const std::string& scenario_path,
                        const std::vector<std::string>& overrides, bool force);

}  // namespace carry::sandbox
