#pragma once
// The `course:` of a scenario: obstacles and generators, inline or in a course
// file of their own (a path relative to the scenario). Rejections carry the
// file, line, column and key like every scenario error.

#include "sandbox/model/scenario.h"
#include "sandbox/model/yaml_reader.h"

namespace carry::sandbox {

/// Reads `course` of `top` (absent: no obstacles). Needs the payload, robots and
/// goal already read: generated obstacles keep clear of the start and the goal,
/// and no obstacle may overlap the team's start.
CourseDef read_course(Section& top, const Scenario& s);

/// The `type:` and geometry keys of one shape (an obstacle, a friction patch), checked;
/// `types` are the shape names allowed. The caller finishes the section.
obstacles::ObstacleDef read_shape(Section& sec, const std::vector<std::string>& types);
/// The shapes that are areas (a friction patch must be one).
std::vector<std::string> closed_shape_names();

}  // namespace carry::sandbox
