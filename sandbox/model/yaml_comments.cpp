#include "sandbox/model/yaml_comments.h"

#include <cctype>
#include <sstream>

namespace carry::sandbox {

namespace {

// One line of block YAML, as far as comments need it.
struct Line {
  enum class Kind { Blank, Comment, Key, Other } kind = Kind::Other;
  int indent = 0;      // of the key (after a sequence dash)
  bool dash = false;   // "- key:": the first key of a sequence item
  std::string key;
  std::string value;   // after the colon, comment removed, trimmed
  std::string comment; // "# ..." after the value, or the whole comment line
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// The position of a comment's '#' in a value: after whitespace, outside quotes.
std::size_t comment_start(const std::string& v) {
  char quote = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const char c = v[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || v[i - 1] == ' ' || v[i - 1] == '\t')) {
      return i;
    }
  }
  return std::string::npos;
}

Line parse(const std::string& raw) {
  Line l;
  const std::string t = trim(raw);
  if (t.empty()) return l.kind = Line::Kind::Blank, l;
  int indent = static_cast<int>(raw.find_first_not_of(' '));
  if (t[0] == '#') return l.kind = Line::Kind::Comment, l.indent = indent, l.comment = t, l;
  std::size_t p = static_cast<std::size_t>(indent);
  if (raw.compare(p, 2, "- ") == 0) {
    l.dash = true;
    p = raw.find_first_not_of(' ', p + 1);
    indent = static_cast<int>(p);
  }
  std::size_t k = p;
  while (k < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[k])) || raw[k] == '_')) ++k;
  if (k == p || k >= raw.size() || raw[k] != ':' || (k + 1 < raw.size() && raw[k + 1] != ' ')) return l;
  l.kind = Line::Kind::Key;
  l.indent = indent;
  l.key = raw.substr(p, k - p);
  std::string v = raw.substr(k + 1);
  if (const auto c = comment_start(v); c != std::string::npos) l.comment = trim(v.substr(c)), v = v.substr(0, c);
  l.value = trim(v);
  return l;
}

// Walks lines keeping the path of block-mapping keys; calls f(line, path, in_sequence).
template <class F>
void walk(const std::string& text, F f) {
  struct Level { int indent; std::string key; bool sequence; };
  std::vector<Level> stack;
  int block_scalar_indent = -1;  // inside a | or > scalar: lines deeper than its key
  std::istringstream in(text);
  std::string raw;
  while (std::getline(in, raw)) {
    Line l = parse(raw);
    if (block_scalar_indent >= 0) {
      const int ind = static_cast<int>(raw.find_first_not_of(' '));
      if (l.kind == Line::Kind::Blank || ind > block_scalar_indent) {
        f(raw, Line{}, std::string(), true);
        continue;
      }
      block_scalar_indent = -1;
    }
    std::string path;
    bool in_sequence = false;
    if (l.kind == Line::Kind::Key) {
      while (!stack.empty() && stack.back().indent >= l.indent) stack.pop_back();
      for (const auto& s : stack) path += s.key + ".", in_sequence = in_sequence || s.sequence;
      in_sequence = in_sequence || l.dash;
      path += l.key;
      stack.push_back({l.indent, l.key, l.dash});
      if (!l.value.empty() && (l.value[0] == '|' || l.value[0] == '>')) block_scalar_indent = l.indent;
    } else if (l.kind == Line::Kind::Other) {
      in_sequence = true;  // a bare "- item" or a continuation: nothing to attach to
    }
    f(raw, l, path, in_sequence);
  }
}

}  // namespace

YamlComments read_yaml_comments(const std::string& text) {
  YamlComments c;
  std::vector<std::string> pending;
  bool seen_key = false;
  walk(text, [&](const std::string&, const Line& l, const std::string& path, bool in_sequence) {
    switch (l.kind) {
      case Line::Kind::Comment:
        pending.push_back(l.comment);
        break;
      case Line::Kind::Blank:
        if (!seen_key && !pending.empty()) c.header.insert(c.header.end(), pending.begin(), pending.end()), pending.clear();
        break;
      case Line::Kind::Key:
        if (!seen_key && !pending.empty() && c.header.empty()) c.header = pending, pending.clear();
        seen_key = true;
        if (!in_sequence) {
          if (!pending.empty()) c.above[path] = pending;
          if (!l.comment.empty()) c.beside[path] = l.comment;
        }
        pending.clear();
        break;
      case Line::Kind::Other:
        pending.clear();
        break;
    }
  });
  return c;
}

std::string with_yaml_comments(const std::string& yaml, const YamlComments& c) {
  std::string out;
  bool header_done = c.header.empty();
  walk(yaml, [&](const std::string& raw, const Line& l, const std::string& path, bool in_sequence) {
    if (!header_done && l.kind != Line::Kind::Comment && l.kind != Line::Kind::Blank) {
      for (const auto& h : c.header) out += h + "\n";
      header_done = true;
    }
    std::string line = raw;
    if (l.kind == Line::Kind::Key && !in_sequence) {
      if (const auto a = c.above.find(path); a != c.above.end())
        for (const auto& comment : a->second) out += std::string(l.indent, ' ') + comment + "\n";
      if (const auto b = c.beside.find(path); b != c.beside.end() && l.comment.empty())
        line += "  " + b->second;
    }
    out += line + "\n";
  });
  if (!yaml.empty() && yaml.back() != '\n' && !out.empty()) out.pop_back();
  return out;
}

}  // namespace carry::sandbox
