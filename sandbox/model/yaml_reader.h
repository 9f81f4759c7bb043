#pragma once
// Typed, located access to a YAML map for the scenario, course and sweep
// loaders. Every key a loader asks for is remembered, so finish() can reject
// the keys nobody asked for with their line and column.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "agents/parameters.h"

namespace carry::sandbox {

/// An interval for a number, open or closed at either end: the one the laws declare theirs with.
using Range = agents::ParamRange;

/// Where values came from: the file name and the paths set on the command line.
struct Origin {
  std::string file;
  std::set<std::string> overridden;  ///< key paths given with --set

  /// "file:line:col: path: message", or "--set key: path: message".
  [[noreturn]] void fail(const YAML::Node& at, const std::string& path,
                         const std::string& message) const;
};

class Section {
 public:
  /// `node` may be undefined or null (an absent section: every key takes its default).
  Section(std::shared_ptr<const Origin> origin, const YAML::Node& node, std::string path);

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const;
  bool has(const std::string& key);

  double number(const std::string& key, double fallback, const Range& range);
  double number(const std::string& key, const Range& range);  ///< required
  int integer(const std::string& key, int fallback, int lo, int hi);
  std::uint64_t unsigned_integer(const std::string& key, std::uint64_t fallback);
  std::string text(const std::string& key, const std::string& fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& options);
  Eigen::Vector2d vec2(const std::string& key, const Eigen::Vector2d& fallback,
                       const Range& each);
  /// A list of [x, y] pairs.
  std::vector<Eigen::Vector2d> vec2_list(const std::string& key, const Range& each);
  /// A scalar (all four entries equal) or a list of four numbers.
  Eigen::Vector4d vec4(const std::string& key, const Eigen::Vector4d& fallback,
                       const Range& each);
  /// `fallback.size()` numbers: one number for all of them, or a list of that many.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback, const Range& each);
  Section section(const std::string& key);
  /// The elements of a list of maps, each as a Section named "key[i]"; empty when absent.
  std::vector<Section> list(const std::string& key);
  /// The origin, for reading an included file with the same conventions.
  const std::shared_ptr<const Origin>& origin() const { return origin_; }
  /// The node this section reads (undefined for an absent section).
  const YAML::Node& yaml() const { return node_; }

  /// The node of a present key, for messages about it.
  YAML::Node node(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;
  /// For a node inside one of this section's values (a list element).
  [[noreturn]] void fail_at(const YAML::Node& at, const std::string& path,
                            const std::string& message) const;
  /// Rejects keys that were never asked for (and duplicated keys); `context`, when given,
  /// says which keys there are instead of the list, e.g. "the avoidance law 'gap' takes ...".
  void finish(const std::string& context = "") const;

 private:
  double to_number(const YAML::Node& n, const std::string& path, const Range& range) const;

  std::shared_ptr<const Origin> origin_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> known_;
};

/// Input files are at most this large [bytes].
constexpr std::uintmax_t kMaxInputBytes = 16u << 20;

/// The text of an input file (what: "scenario file", ...): a regular file of at most
/// kMaxInputBytes, else an InputError naming it.
std::string read_input_file(const std::string& path, const std::string& what);

/// Parses YAML text of one document; a syntax error is an InputError
/// "file:line:column: YAML syntax: ...", more than one document an InputError too.
YAML::Node load_yaml(const std::string& text, const std::string& file);

/// Applies "a.b.c=value" (value parsed as YAML) to `root`. Throws InputError
/// for a malformed override. Returns the key path.
std::string apply_override(YAML::Node& root, const std::string& assignment);

}  // namespace carry::sandbox
