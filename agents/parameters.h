#pragma once
// The parameters a law declares, in the spirit of OMPL's ParamSet and ARGoS's per-controller
// <params>: one table per law of each key's unit, allowed range, default and meaning. The
// scenario loader and writer, `--set`, sweeps, the window's controls and the law tables of
// docs/scenarios.md (`carry laws --markdown`) are all made from it, so a law defined outside
// carry declares its keys exactly as the built-in ones do:
//
//   const ParamTable& table() {
//     static const ParamTable t = {
//         {"k", "N s/m", ParamRange::positive(), {0.2}, "proportional gain"},
//         {"leak_rate", "1/s", ParamRange::non_negative(), {0.05}, "how fast the integral forgets"}};
//     return t;
//   }
//
// A law reads its values by key (Params::number) when it is made and in set_params(), never in
// its control tick.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace carry::agents {

/// An interval of allowed values, open or closed at either end.
struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  bool contains(double x) const;
  /// "> 0", ">= 0", "in (0, 90)", "finite".
  std::string describe() const;

  static ParamRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static ParamRange non_negative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static ParamRange any() { return {}; }
};

/// What a parameter's entries are: numbers, whole numbers, or a switch (0 false, 1 true).
enum class ParamKind { Number, Integer, Boolean };

/// One declared parameter.
struct ParamSpec {
  std::string key;   ///< as written in the law's block of a scenario file
  std::string unit;  ///< "N s/m"; "" for a pure number
  ParamRange range;  ///< each entry must lie in it
  /// The default; its size is the parameter's (1, or 4 for gamma's [m, a_fx, a_fy, a_v]). A
  /// parameter of more than one entry may be written as one number for all of them.
  std::vector<double> value;
  std::string doc;  ///< one line, for the docs and the window
  /// A distance the range sensor must reach (sensing.range >= it): a law's influence distance.
  bool within_sensing = false;
  /// The window may change it while a run goes on (false: an initial value such as theta0).
  bool live = true;
  ParamKind kind = ParamKind::Number;  ///< a Boolean's range is [0, 1]; files write true, false

  std::size_t size() const { return value.size(); }
};

/// A law's parameters, in the order it declares them.
using ParamTable = std::vector<ParamSpec>;

/// A value as files, messages and docs show it: the stream's default, six significant digits.
std::string value_text(double x);

/// The spec of `key` in `table`, or nullptr.
const ParamSpec* find_param(const ParamTable& table, const std::string& key);
/// The table's keys joined by ", ", for messages.
std::string param_keys(const ParamTable& table);

/// Values by key: what a scenario gives one law.
class Params {
 public:
  Params() = default;
  /// Every parameter of `table` at its default.
  explicit Params(const ParamTable& table);

  bool has(const std::string& key) const;
  /// The value of a one-entry parameter; throws std::invalid_argument if `key` is not held.
  double number(const std::string& key) const;
  /// A one-entry Boolean parameter.
  bool flag(const std::string& key) const { return number(key) != 0.0; }
  /// A four-entry parameter as a vector.
  Eigen::Vector4d vec4(const std::string& key) const;
  const std::vector<double>& values(const std::string& key) const;

  /// Sets (or adds) `key`.
  void set(const std::string& key, std::vector<double> v);
  void set(const std::string& key, double v) { set(key, std::vector<double>{v}); }
  void set(const std::string& key, const Eigen::Vector4d& v) { set(key, std::vector<double>{v(0), v(1), v(2), v(3)}); }

  /// (key, values) in the order they were set.
  const std::vector<std::pair<std::string, std::vector<double>>>& entries() const { return entries_; }
  bool operator==(const Params& o) const { return entries_ == o.entries_; }
  bool operator!=(const Params& o) const { return !(*this == o); }

 private:
  std::vector<std::pair<std::string, std::vector<double>>> entries_;
};

/// "" when `v` suits `spec` (its size, each entry finite, in range and of its kind), else why
/// not: "must be > 0", "needs 4 entries", "must be a whole number", "must be true or false".
std::string check_param(const ParamSpec& spec, const std::vector<double>& v);

/// Throws std::invalid_argument "<who>: <key> must be ..., got <value>" unless `params` holds
/// exactly the keys of `table`, each suiting its spec.
void check_params(const ParamTable& table, const Params& params, const std::string& who);

/// The largest value among the table's within_sensing parameters in `params` (0 when none):
/// the distance sensing.range must reach.
double sensing_reach(const ParamTable& table, const Params& params);

}  // namespace carry::agents
