# Embedding carry's simulation in a program of your own, against the installed package.
cmake_minimum_required(VERSION 3.20)
project(carry_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(carry REQUIRED)
add_executable(embed embed.cpp)
target_link_libraries(embed PRIVATE carry::run)
