// A scenario saved again keeps its author's comments above and beside the keys they
// were written at (issue 15), and the comments change no value.

#include <catch2/catch.hpp>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/model/yaml_comments.h"
#include "test_support.h"

using namespace carry::sandbox;
using Catch::Matchers::Contains;

namespace {
using carry::test::read_text;
// The position of `needle` in `text`, which must hold it.
std::size_t at(const std::string& text, const std::string& needle) {
  const auto p = text.find(needle);
  INFO(needle);
  REQUIRE(p != std::string::npos);
  return p;
}
}  // namespace

TEST_CASE("sandbox: comments are read by the key they stand above or beside", "[sandbox][scenario]") {
  const std::string text =
      "# A header,\n# two lines.\n\nname: x\n"
      "description: |\n  # not a comment: the description's text\n  key: neither\n"
      "controller:\n  # the paper's gain\n  k: 0.2   # N s/m\n  gamma: [1, 1]  # 'quoted # kept'\n"
      "course:\n  obstacles:\n    # inside a sequence: not tracked\n    - {type: circle}\n"
      "task: {v_des: 0.1}  # flow: beside the key\n"
      "label: 'a # in quotes'\n";
  const YamlComments c = read_yaml_comments(text);
  CHECK(c.header == std::vector<std::string>{"# A header,", "# two lines."});
  REQUIRE(c.above.count("controller.k") == 1);
  CHECK(c.above.at("controller.k") == std::vector<std::string>{"# the paper's gain"});
  CHECK(c.beside.at("controller.k") == "# N s/m");
  CHECK(c.beside.at("controller.gamma") == "# 'quoted # kept'");
  CHECK(c.beside.at("task") == "# flow: beside the key");
  CHECK(c.beside.count("label") == 0);
  CHECK(c.above.count("description") == 0);
  CHECK(c.above.count("key") == 0);                    // block scalar text is not YAML
  CHECK(c.above.count("course.obstacles.type") == 0);  // nor tracked inside sequences
  CHECK(c.above.size() == 1);
}

TEST_CASE("sandbox: written YAML gets its comments back at the same key paths", "[sandbox][scenario]") {
  YamlComments c;
  c.header = {"# header"};
  c.above["controller.k"] = {"# why k"};
  c.above["task"] = {"# the task"};
  c.beside["controller.k"] = "# N s/m";
  c.beside["task"] = "# beside a block";
  c.above["gone"] = {"# of a key no longer written"};
  const std::string yaml = "# writer's line\nname: x\ncontroller:\n  kind: composite\n  k: 0.2\ntask:\n  v_des: 0.1\n";
  const std::string out = with_yaml_comments(yaml, c);
  CHECK(out ==
        "# writer's line\n# header\nname: x\ncontroller:\n  kind: composite\n  # why k\n  k: 0.2  # N s/m\n"
        "# the task\ntask:  # beside a block\n  v_des: 0.1\n");
  CHECK(with_yaml_comments(yaml, YamlComments{}) == yaml);
}

TEST_CASE("sandbox: a shipped scenario saved again keeps its comments and its values", "[sandbox][scenario]") {
  const std::string name = GENERATE("scenarios/paper_n6", "courses/fig9", "scenarios/friction_patch");
  const std::string source = carry::test::source_path("assets/" + name + ".yaml");
  const Scenario a = load_scenario(source);
  const std::string path = carry::test::temp_dir("comments") + "/saved.yaml";
  save_scenario(a, path);
  const std::string saved = read_text(path), original = read_text(source);
  // Every comment line of the original above a key outside a sequence is in the saved file.
  const YamlComments c = read_yaml_comments(original);
  REQUIRE(!c.header.empty());
  for (const auto& h : c.header) CHECK_THAT(saved, Contains(h));
  for (const auto& [key, lines] : c.above)
    for (const auto& l : lines) CHECK_THAT(saved, Contains(l));
  // Comments change nothing: the file reads back as the scenario written without them.
  CHECK(scenario_yaml(load_scenario(path)) == scenario_yaml(a));
}

TEST_CASE("sandbox: fig9's comment on the attachments stays above robots.attach", "[sandbox][scenario]") {
  const Scenario a = load_scenario(carry::test::source_path("assets/courses/fig9.yaml"));
  const std::string path = carry::test::temp_dir("comments") + "/fig9.yaml";
  save_scenario(a, path);
  const std::string saved = read_text(path);
  const std::size_t comment = at(saved, "  # Four at the corners");
  CHECK(at(saved, "robots:") < comment);
  CHECK(saved.compare(saved.find('\n', comment) + 1, 9, "  attach:") == 0);
  CHECK(at(saved, "# A course like the paper's Fig. 9") < at(saved, "name: fig9"));
}
