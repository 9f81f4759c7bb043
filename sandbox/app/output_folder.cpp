#include "sandbox/app/output_folder.h"

#include <filesystem>
#include <fstream>

#include "sandbox/model/input_error.h"
#include "sandbox/recording/summary_json.h"

namespace carry::sandbox {

namespace {

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ea, eb;
  const auto ca = fs::weakly_canonical(a, ea), cb = fs::weakly_canonical(b, eb);
  return ea || eb ? a == b : ca == cb;
}

std::string describe(const std::string& scenario, const std::vector<std::string>& overrides) {
  std::string d = scenario;
  for (const auto& o : overrides) d += " --set " + o;
  return d;
}

}  // namespace

void refuse_another_run(const std::string& out_dir, const std::string& summary_name, const std::string& scenario_path,
                        const std::vector<std::string>& overrides, bool force) {
  if (force) return;
  const std::string path = (std::filesystem::path(out_dir) / (summary_name.empty() ? "summary.json" : summary_name)).string();
  std::ifstream in(path);
  if (!in) return;
  Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || j.value("program", "") != "carry") return;  // not a carry summary
  const std::string scenario = j.value("scenario", "");
  std::vector<std::string> before;
  if (j.contains("overrides") && j["overrides"].is_array())
    for (const auto& o : j["overrides"])
      if (o.is_string()) before.push_back(o.get<std::string>());
  if (same_file(scenario, scenario_path) && before == overrides) return;
  throw InputError(out_dir + ": holds the outputs of another run (" + describe(scenario, before) +
                   "); give this run its own --out, or --force to replace them");
}

}  // namespace carry::sandbox
