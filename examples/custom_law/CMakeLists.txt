# A control law defined outside carry's sources, registered by name and run from a
# scenario file, against the installed package (core for the law and the run, video for
# the MP4).
cmake_minimum_required(VERSION 3.20)
project(carry_custom_law LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(carry REQUIRED COMPONENTS core video)
add_executable(custom_law leaky_pi_law.cpp main.cpp)
target_link_libraries(custom_law PRIVATE carry::video)
