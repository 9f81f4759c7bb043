# The controllers: Eigen only. No Box2D, OpenCV, OMPL or sandbox/ header may be
# included here; tests/agents_include_check.cmake enforces it.
add_library(carry_agents
  first_order_filter.cpp
  power_regressor.cpp
  repulsive_term.cpp
  composite_law.cpp
  control_law_registry.cpp
  transport_agent.cpp
)
add_library(carry::agents ALIAS carry_agents)
target_include_directories(carry_agents PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(carry_agents PUBLIC Eigen3::Eigen)
