# Obstacle shapes, course generators (seeded) and the range-sensing model: Box2D and Eigen.
add_library(carry_obstacles
  generators.cpp
  obstacle.cpp
  range_sensor.cpp
)
add_library(carry::obstacles ALIAS carry_obstacles)
target_link_libraries(carry_obstacles PUBLIC box2d::box2d Eigen3::Eigen)
carry_library(carry_obstacles obstacles HEADERS generators.h obstacle.h random.h range_sensor.h)
