# Benchmarks: built with the project, never run by ctest. See docs/performance.md.
foreach(name simulation video sensing planning team_size)
  add_executable(carry_bench_${name} bench_${name}.cpp)
  target_link_libraries(carry_bench_${name} PRIVATE carry::app carry::video_library)
  target_compile_definitions(carry_bench_${name} PRIVATE CARRY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
