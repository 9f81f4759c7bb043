#pragma once
// What the drawing module (drawing_module_entry.cpp) gives the carry executable: C
// entry points found by name with dlsym. The two are built from one source tree; the
// version check refuses a module left by another build.

#include "sandbox/app/viewer.h"
#include "sandbox/run/drawing.h"

namespace carry::sandbox {

inline constexpr const char* kDrawingModuleFile = "carry_drawing.so";
inline constexpr const char* kDrawingModuleVersionSymbol = "carry_drawing_module_version";
inline constexpr const char* kDrawingSymbol = "carry_drawing_module_drawing";
inline constexpr const char* kViewSymbol = "carry_drawing_module_view";

using DrawingEntry = const Drawing* (*)();
using ViewEntry = int (*)(const Scenario&, const ViewOptions&);

}  // namespace carry::sandbox
