#pragma once
// The comments of a YAML scenario file, by the key they stand above or beside, so that a
// file written again (the window's `s`) keeps the author's notes of intent. yaml-cpp
// drops comments on load; this reads them from the text. Keys are dotted paths of block
// mappings (controller.k); comments inside sequences (a course's obstacle list) or inside
// block scalars are not tracked, and a key the writer no longer writes loses its comment.

#include <map>
#include <string>
#include <vector>

namespace carry::sandbox {

struct YamlComments {
  std::vector<std::string> header;                          ///< comment lines above the first key
  std::map<std::string, std::vector<std::string>> above;    ///< key path: the comment lines above it
  std::map<std::string, std::string> beside;                ///< key path: the comment after its value
};

YamlComments read_yaml_comments(const std::string& text);

/// `yaml` (block style, as the scenario writer emits it) with the comments put back above
/// and beside the keys of the same path, the header after yaml's own leading comments.
std::string with_yaml_comments(const std::string& yaml, const YamlComments& comments);

}  // namespace carry::sandbox
