# The controllers: Eigen only. No Box2D, OpenCV, OMPL or sandbox/ header may be
# included here; tests/check_agents_includes.cmake enforces it.
add_library(carry_agents
  first_order_filter.cpp
  power_regressor.cpp
  repulsive_term.cpp
  safety_filter.cpp
  team_silhouette.cpp
  vortex_law.cpp
  gap_law.cpp
  gap_footprint.cpp
  escape_law.cpp
  local_map.cpp
  map_law.cpp
  composite_law.cpp
  speed_profile.cpp
  control_law_registry.cpp
  law_check.cpp
  agent_batch.cpp
  parameters.cpp
  transport_agent.cpp
)
add_library(carry::agents ALIAS carry_agents)
target_link_libraries(carry_agents PUBLIC Eigen3::Eigen)
carry_library(carry_agents agents COMPONENT core HEADERS
  agent_batch.h avoidance_law.h composite_law.h control_law.h controller_config.h escape_law.h first_order_filter.h gap_law.h
  law_check.h local_map.h map_law.h measurement.h parameters.h power_regressor.h repulsive_term.h rotated.h safety_filter.h speed_profile.h team_silhouette.h transport_agent.h vortex_law.h)
