# Embedding carry's simulation in a program of your own, against the installed package's
# core component: Eigen, Box2D and yaml-cpp are all it asks for (no OpenCV).
cmake_minimum_required(VERSION 3.20)
project(carry_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(carry REQUIRED COMPONENTS core)
add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE carry::core)
