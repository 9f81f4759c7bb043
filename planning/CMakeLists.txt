# The OMPL adapter: footprint validity with Box2D shapes, planner choice, seeds,
# simplification, goal lines. Links libompl alone: Debian's OMPL_LIBRARIES names
# Boost libraries that libompl-dev does not install.
find_package(ompl REQUIRED)

add_library(carry_planning
  footprint_checker.cpp
  planner.cpp
)
add_library(carry::planning ALIAS carry_planning)
target_include_directories(carry_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIR})
target_link_libraries(carry_planning PUBLIC carry::obstacles Eigen3::Eigen PRIVATE box2d::box2d ompl)
carry_library(carry_planning planning COMPONENT core HEADERS planner.h planning_problem.h)
