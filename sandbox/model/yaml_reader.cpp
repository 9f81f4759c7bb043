#include "sandbox/model/yaml_reader.h"

#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/model/input_error.h"

namespace carry::sandbox {

namespace {

std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  if (n.IsMap()) return "a map";
  return "nothing";
}

}  // namespace

void Origin::fail(const YAML::Node& at, const std::string& path,
                  const std::string& message) const {
  // A value from --set has no line in the file: name the option instead.
  for (std::string p = path;; p = p.substr(0, p.rfind('.'))) {
    const std::string element_of = p.substr(0, p.find('['));  // "a.b[1]" is a value of "a.b"
    if (overridden.count(p) || overridden.count(element_of))
      throw InputError("--set " + (overridden.count(p) ? p : element_of) + ": " + path + ": " + message);
    if (p.find('.') == std::string::npos) break;
  }
  std::ostringstream s;
  s << file;
  if (at.IsDefined() && at.Mark().line >= 0)
    s << ":" << at.Mark().line + 1 << ":" << at.Mark().column + 1;
  s << ": " << (path.empty() ? "(top level)" : path) << ": " << message;
  throw InputError(s.str());
}

Section::Section(std::shared_ptr<const Origin> origin, const YAML::Node& node, std::string path)
    : origin_(std::move(origin)), node_(node), path_(std::move(path)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    origin_->fail(node_, path_, "expected a map of keys, got " + shown(node_));
}

std::string Section::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool Section::has(const std::string& key) {
  known_.insert(key);
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node Section::node(const std::string& key) const {
  if (node_.IsMap()) {
    const YAML::Node n = node_[key];
    if (n.IsDefined()) return n;
  }
  return node_;
}

void Section::fail(const std::string& key, const std::string& message) const {
  origin_->fail(node(key), key_path(key), message);
}

void Section::fail_here(const std::string& message) const {
  origin_->fail(node_, path_, message);
}

void Section::fail_at(const YAML::Node& at, const std::string& path,
                      const std::string& message) const {
  origin_->fail(at, path, message);
}

double Section::to_number(const YAML::Node& n, const std::string& path,
                          const Range& range) const {
  double x = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) origin_->fail(n, path, "expected a number, got " + shown(n));
  if (!std::isfinite(x)) origin_->fail(n, path, "must be a finite number, got " + shown(n));
  if (!range.contains(x))
    origin_->fail(n, path, "must be " + range.describe() + ", got " + agents::value_text(x));
  return x;
}

double Section::number(const std::string& key, double fallback, const Range& range) {
  if (!has(key)) return fallback;
  return to_number(node_[key], key_path(key), range);
}

double Section::number(const std::string& key, const Range& range) {
  if (!has(key)) fail_here("missing required key '" + key + "'");
  return to_number(node_[key], key_path(key), range);
}

int Section::integer(const std::string& key, int fallback, int lo, int hi) {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  long long v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) fail(key, "expected a whole number, got " + shown(n));
  if (v < lo || v > hi)
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  return static_cast<int>(v);
}

std::uint64_t Section::unsigned_integer(const std::string& key, std::uint64_t fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  // yaml-cpp accepts "-1" as a huge unsigned number: reject a sign explicitly.
  if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-')
    fail(key, "expected a whole number >= 0, got " + shown(n));
  try {
    return n.as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a whole number >= 0, got " + shown(n));
  }
}

std::string Section::text(const std::string& key, const std::string& fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) fail(key, "expected a string, got " + shown(n));
  return n.Scalar();
}

bool Section::boolean(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  bool v = false;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) fail(key, "expected true or false, got " + shown(n));
  return v;
}

std::string Section::choice(const std::string& key, const std::string& fallback,
                            const std::vector<std::string>& options) {
  const std::string v = text(key, fallback);
  for (const auto& o : options)
    if (v == o) return v;
  std::string list;
  for (const auto& o : options) list += (list.empty() ? "" : ", ") + o;
  fail(key, "must be one of " + list + ", got '" + v + "'");
}

Eigen::Vector2d Section::vec2(const std::string& key, const Eigen::Vector2d& fallback,
                              const Range& each) {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() != 2) fail(key, "expected [x, y], got " + shown(n));
  return {to_number(n[0], key_path(key) + "[0]", each), to_number(n[1], key_path(key) + "[1]", each)};
}

std::vector<Eigen::Vector2d> Section::vec2_list(const std::string& key, const Range& each) {
  std::vector<Eigen::Vector2d> out;
  if (!has(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list of [x, y], got " + shown(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    const YAML::Node e = n[i];
    if (!e.IsSequence() || e.size() != 2) origin_->fail(e, p, "expected [x, y], got " + shown(e));
    out.emplace_back(to_number(e[0], p + "[0]", each), to_number(e[1], p + "[1]", each));
  }
  return out;
}

Eigen::Vector4d Section::vec4(const std::string& key, const Eigen::Vector4d& fallback,
                              const Range& each) {
  const auto v = numbers(key, {fallback(0), fallback(1), fallback(2), fallback(3)}, each);
  return {v[0], v[1], v[2], v[3]};
}

std::vector<double> Section::numbers(const std::string& key, const std::vector<double>& fallback, const Range& each) {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  const std::size_t size = fallback.size();
  if (n.IsScalar()) return std::vector<double>(size, to_number(n, key_path(key), each));
  if (!n.IsSequence() || n.size() != size)
    fail(key, "expected a number or a list of " + std::to_string(size) + " numbers, got " + shown(n));
  std::vector<double> v(size);
  for (std::size_t i = 0; i < size; ++i) v[i] = to_number(n[i], key_path(key) + "[" + std::to_string(i) + "]", each);
  return v;
}

Section Section::section(const std::string& key) {
  known_.insert(key);
  return Section(origin_, node_.IsMap() ? node_[key] : YAML::Node(), key_path(key));
}

std::vector<Section> Section::list(const std::string& key) {
  std::vector<Section> out;
  if (!has(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list, got " + shown(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap()) origin_->fail(n[i], p, "expected a map, got " + shown(n[i]));
    out.emplace_back(origin_, n[i], p);
  }
  return out;
}

void Section::finish(const std::string& context) const {
  if (!node_.IsMap()) return;
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!seen.insert(k).second) origin_->fail(it->first, key_path(k), "duplicate key");
    if (!known_.count(k)) {
      std::string list;
      for (const auto& o : known_) list += (list.empty() ? "" : ", ") + o;
      origin_->fail(it->first, key_path(k),
                    context.empty() ? "unknown key (expected one of: " + list + ")" : "unknown key: " + context);
    }
  }
}

std::string read_input_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path + ": cannot open the " + what + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": the " + what + " must be a regular file");
  if (fs::file_size(path, ec) > kMaxInputBytes)
    throw InputError(path + ": the " + what + " is larger than 16 MiB; that is not a scenario");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the " + what);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

namespace {

// The line (1-based) of a document marker (--- or ... at column 0) that has content
// after it and before it: a second document; 0 when there is none. yaml-cpp's LoadAll
// cannot be used to count them: it loops, allocating without bound, on some malformed
// inputs (a stray ',', its issue 1040), found by fuzzing.
int second_document_line(const std::string& text) {
  std::istringstream in(text);
  bool content = false, marker = false;
  int line = 0, marker_line = 0;
  for (std::string l; std::getline(in, l);) {
    ++line;
    const bool is_marker = (l.rfind("---", 0) == 0 || l.rfind("...", 0) == 0) &&
                           (l.size() == 3 || std::isspace(static_cast<unsigned char>(l[3])));
    if (is_marker) {
      if (content && !marker) marker = true, marker_line = line;
      continue;
    }
    const auto first = l.find_first_not_of(" \t\r");
    if (first == std::string::npos || l[first] == '#') continue;
    if (marker) return marker_line;
    content = true;
  }
  return 0;
}

}  // namespace

YAML::Node load_yaml(const std::string& text, const std::string& file) {
  try {
    if (const int line = second_document_line(text))
      throw InputError(file + ":" + std::to_string(line) + ": a second YAML document starts here (after ---); give one");
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream msg;
    msg << file << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": YAML syntax: " << e.msg;
    throw InputError(msg.str());
  }
}

std::string apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + path + ": cannot parse the value: " + e.msg);
  }
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) {
    if (k.empty()) throw InputError("--set " + path + ": empty key in the path");
    if (k.find_first_of("[]") != std::string::npos)
      throw InputError("--set " + path + ": list elements are numbered with dots, e.g. course.generators.0.count=5");
    keys.push_back(k);
  }
  if (!path.empty() && path.back() == '.') throw InputError("--set " + path + ": empty key in the path");
  // Walk with reset(): assigning one Node to another would overwrite the tree.
  // A number selects an element of an existing list: course.generators.0.count=8.
  auto index_of = [&](const YAML::Node& n, const std::string& k) -> long {
    if (!n.IsSequence()) return -1;
    if (k.find_first_not_of("0123456789") != std::string::npos)
      throw InputError("--set " + path + ": '" + k + "' indexes a list: give a number");
    if (k.size() > 9) throw InputError("--set " + path + ": index " + k + " is past the end of the list");
    const long i = std::stol(k);
    if (i >= static_cast<long>(n.size()))
      throw InputError("--set " + path + ": the list has " + std::to_string(n.size()) + " elements");
    return i;
  };
  YAML::Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next;
    if (const long at = index_of(cur, keys[i]); at >= 0) {
      next.reset(cur[at]);
    } else {
      if (cur[keys[i]].IsDefined() && !cur[keys[i]].IsMap() && !cur[keys[i]].IsSequence() && !cur[keys[i]].IsNull())
        throw InputError("--set " + path + ": '" + keys[i] + "' is not a map in the scenario");
      if (!cur[keys[i]].IsDefined() || cur[keys[i]].IsNull()) cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[keys[i]]);
    }
    cur.reset(next);
  }
  if (const long at = index_of(cur, keys.back()); at >= 0)
    cur[at] = value;
  else
    cur[keys.back()] = value;
  // Errors name list elements as key[i]: record the path that way too.
  std::string located;
  for (const auto& k : keys) located += k.find_first_not_of("0123456789") == std::string::npos ? "[" + k + "]" : (located.empty() ? "" : ".") + k;
  return located;
}

}  // namespace carry::sandbox
