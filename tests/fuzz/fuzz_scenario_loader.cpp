// libFuzzer: any bytes as a scenario file. The loader must accept them or throw
// InputError (a bad scenario); anything else, or a sanitizer finding, is a bug.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sandbox/model/input_error.h"
#include "sandbox/model/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    carry::sandbox::parse_scenario(text, "fuzz.yaml");
  } catch (const carry::sandbox::InputError&) {
    // a clear message for a bad file: the expected outcome
  }
  return 0;
}
