#pragma once
// The half of carry that draws (MP4s, figures, plots, the window) lives in a module,
// carry_drawing.so, loaded only by the commands that draw: OpenCV, cairo and the GUI
// stack they bring (over 250 shared libraries) would otherwise be loaded by every command
// and cost `carry validate` or `carry run` without a video most of their start-up.

#include <string>

#include "sandbox/app/viewer.h"
#include "sandbox/run/drawing.h"

namespace carry::sandbox {

/// Loads the module from `path` instead of beside the executable: for a program whose
/// executable is not carry's (the Python package, run by python3). Before the first use.
void set_drawing_module_path(const std::string& path);

/// The module's Drawing, loading the module on first use. Throws std::runtime_error
/// naming the module's path and the loader's reason when it cannot be loaded.
const Drawing& drawing_module();

/// The module's Drawing for a sweep's plots, or nullptr (saying why on stderr) when it
/// cannot be loaded: the results and tables do not need it.
const Drawing* drawing_for_plots();

/// `carry view`'s window, from the module.
int view_from_module(const Scenario& scenario, const ViewOptions& options);

}  // namespace carry::sandbox
