#pragma once
// Writing a whole file so that a reader never sees half of it, and reading one whole.

#include <string>

namespace carry::sandbox {

/// Writes text to path via a temporary file and rename. Throws std::runtime_error
/// naming the path when it cannot.
void write_file_atomically(const std::string& path, const std::string& text);

/// The whole text of path; empty when it cannot be read.
std::string read_whole_file(const std::string& path);

}  // namespace carry::sandbox
