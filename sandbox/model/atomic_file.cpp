#include "sandbox/model/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace carry::sandbox {

void write_file_atomically(const std::string& path, const std::string& text) {
  // A name of this process's own: shards of a sweep may write the same file at once.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (written && !closed) err = errno;
  if (written && closed && std::rename(tmp.c_str(), path.c_str()) == 0) return;
  if (written && closed) err = errno;
  std::remove(tmp.c_str());  // nothing half-written left behind
  throw std::runtime_error(path + ": cannot write: " + std::strerror(err));
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace carry::sandbox
