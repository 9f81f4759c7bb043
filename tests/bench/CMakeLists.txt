# Benchmarks: built with the project, never run by ctest. See docs/performance.md.
add_executable(carry_bench_simulation bench_simulation.cpp)
target_link_libraries(carry_bench_simulation PRIVATE carry::sandbox)
target_compile_definitions(carry_bench_simulation PRIVATE CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(carry_bench_video bench_video.cpp)
target_link_libraries(carry_bench_video PRIVATE carry::sandbox carry::video)
target_compile_definitions(carry_bench_video PRIVATE CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(carry_bench_sensing bench_sensing.cpp)
target_link_libraries(carry_bench_sensing PRIVATE carry::sandbox)
target_compile_definitions(carry_bench_sensing PRIVATE CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(carry_bench_planning bench_planning.cpp)
target_link_libraries(carry_bench_planning PRIVATE carry::sandbox carry::planning)
target_compile_definitions(carry_bench_planning PRIVATE CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
