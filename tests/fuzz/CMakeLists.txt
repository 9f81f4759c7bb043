# libFuzzer targets (CARRY_FUZZ=ON with clang; off by default). Each reads its
# inputs as scenario files; the seed corpus is every YAML file of assets/ and
# tests/data/. A run: docs/fuzzing.md.
foreach(target fuzz_scenario_loader fuzz_world_steps)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE carry::run)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
