// shortest_float_text against the function it replaces, std::to_chars(first, last, float):
// the same bytes for whole binades, the edges of the format (subnormals, powers of two and
// ten, integers round 2^24, the largest float) and random bit patterns. Every one of the 2^32
// floats was compared once by hand (docs/performance.md); CARRY_FLOAT_TEXT_EXHAUSTIVE=1
// makes this test do that again (about 2 minutes on 2 cores).

#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sandbox/recording/float_text.h"

using carry::sandbox::shortest_float_text;

namespace {

std::uint32_t bits_of(float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

float from_bits(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::string ours(float f) {
  char buf[carry::sandbox::kFloatTextRoom];
  char* end = shortest_float_text(buf, f);
  REQUIRE(end - buf <= carry::sandbox::kFloatTextMax);
  return std::string(buf, end);
}

std::string standard(float f) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, f).ptr);
}

// The bit patterns in [first, last) whose text differs, the first few of them.
std::vector<std::uint32_t> differing(std::uint64_t first, std::uint64_t last, std::uint64_t stride = 1) {
  std::vector<std::uint32_t> bad;
  for (std::uint64_t u = first; u < last && bad.size() < 5; u += stride) {
    const float f = from_bits(static_cast<std::uint32_t>(u));
    if (ours(f) != standard(f)) bad.push_back(static_cast<std::uint32_t>(u));
  }
  return bad;
}

}  // namespace

TEST_CASE("shortest_float_text writes what std::to_chars writes, for every float of whole binades") {
  // [1, 2) and [0.5, 1): telemetry's angles and speeds; [2^23, 2^24): the last binade of
  // integers written without zeros; the smallest normals; the largest floats.
  for (std::uint32_t exponent : {127u, 126u, 150u, 1u, 254u}) {
    INFO("binade with biased exponent " << exponent);
    CHECK(differing(std::uint64_t{exponent} << 23, std::uint64_t{exponent + 1} << 23).empty());
  }
}

TEST_CASE("shortest_float_text at the edges of the format and of the algorithm") {
  const float big = std::numeric_limits<float>::max();
  std::vector<float> edges = {0.0f, -0.0f, 1.0f, -1.0f, 0.1f, 0.3f, 2.0f / 3.0f, 1e-3f, 1e-4f, 1e-5f, 123456.0f,
                              16777216.0f, 16777217.0f, 33554432.0f, 1e7f, 1e8f, 1e9f, 1e10f, 1.17549435e-38f,
                              std::numeric_limits<float>::denorm_min(), big, -big,
                              std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()};
  for (int e = -45; e <= 38; ++e) edges.push_back(std::pow(10.0f, static_cast<float>(e)));
  for (int e = -149; e <= 127; ++e) {  // powers of two and their neighbours: the narrower interval below
    const float p = std::ldexp(1.0f, e);
    edges.insert(edges.end(), {p, std::nextafter(p, 0.0f), std::nextafter(p, big)});
  }
  for (std::uint32_t t = 0; t < 4096; ++t) edges.push_back(from_bits(t));  // subnormals, 10 t below 8
  for (float f : edges) {
    INFO("bits " << std::hex << bits_of(f));
    CHECK(ours(f) == standard(f));
    CHECK(ours(-f) == standard(-f));
  }
  CHECK(ours(std::numeric_limits<float>::quiet_NaN()) == standard(std::numeric_limits<float>::quiet_NaN()));
  // Hand-checked texts, so that both cannot be wrong together.
  CHECK(ours(0.1f) == "0.1");
  CHECK(ours(-2.5e-7f) == "-2.5e-07");
  CHECK(ours(1e10f) == "1e+10");
  CHECK(ours(0.001f) == "0.001");       // a tie in length: fixed
  CHECK(ours(0.0001f) == "1e-04");
  CHECK(ours(16777216.0f) == "16777216");
  CHECK(ours(3.4028235e38f) == "3.4028235e+38");
  CHECK(ours(1.4e-45f) == "1e-45");
}

TEST_CASE("shortest_float_text on random bit patterns, and on all of them when asked") {
  std::mt19937 rng(26);
  std::vector<std::uint32_t> bad;
  for (int k = 0; k < 2'000'000 && bad.size() < 5; ++k) {
    const std::uint32_t bits = rng();
    const float f = from_bits(bits);
    if (std::isfinite(f) && ours(f) != standard(f)) bad.push_back(bits);
  }
  CHECK(bad.empty());
  if (std::getenv("CARRY_FLOAT_TEXT_EXHAUSTIVE")) CHECK(differing(0, std::uint64_t{1} << 32).empty());
}
