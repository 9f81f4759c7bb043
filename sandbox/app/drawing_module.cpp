#include "sandbox/app/drawing_module.h"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sandbox/app/drawing_module_abi.h"
#include "sandbox/model/version.h"

namespace carry::sandbox {

namespace {

namespace fs = std::filesystem;

std::string& module_path() {
  static std::string path;
  return path;
}

// The path given, else beside the executable (the build tree), else where `cmake --install`
// puts it (CARRY_MODULE_DIR: the module folder relative to the executable's).
void* load_module() {
  static void* handle = [] {
    const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
    std::vector<fs::path> candidates = {exe_dir / kDrawingModuleFile,
                                        (exe_dir / CARRY_MODULE_DIR / kDrawingModuleFile).lexically_normal()};
    if (!module_path().empty()) candidates = {module_path()};
    std::string why;
    for (const auto& path : candidates) {
      if (!fs::exists(path)) continue;
      if (void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        const auto version = reinterpret_cast<const char* (*)()>(dlsym(h, kDrawingModuleVersionSymbol));
        if (version && std::strcmp(version(), kVersion) == 0) return h;
        why = path.string() + " is of another carry version (" + (version ? version() : "unknown") + ", not " +
              kVersion + ")";
        dlclose(h);
        continue;
      }
      why = dlerror();
    }
    if (why.empty()) {
      why = "not found at " + candidates[0].string();
      if (candidates.size() > 1) why += " nor " + candidates[1].string();
    }
    throw std::runtime_error("cannot load carry's drawing module, which videos, figures, plots, plans and the "
                             "window need: " + why);
  }();
  return handle;
}

template <class F>
F entry(const char* name) {
  auto f = reinterpret_cast<F>(dlsym(load_module(), name));
  if (!f) throw std::runtime_error(std::string("carry's drawing module has no ") + name);
  return f;
}

}  // namespace

void set_drawing_module_path(const std::string& path) { module_path() = path; }

const Drawing& drawing_module() {
  static const Drawing* d = entry<DrawingEntry>(kDrawingSymbol)();
  return *d;
}

const Drawing* drawing_for_plots() {
  try {
    return &drawing_module();
  } catch (const std::exception& e) {
    std::cerr << "note: no plots: " << e.what() << "\n";
    return nullptr;
  }
}

int view_from_module(const Scenario& scenario, const ViewOptions& options) {
  return entry<ViewEntry>(kViewSymbol)(scenario, options);
}

}  // namespace carry::sandbox
