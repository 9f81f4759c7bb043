#include "sandbox/recording/float_text.h"

#include <charconv>
#include <cstdint>
#include <cstring>

namespace carry::sandbox {

namespace {

// Schubfach (R. Giulietti, "The Schubfach way to render doubles", 2020), binary32: the
// decimals of the rounding interval of c 2^q found with one 64-bit approximation g of 10^-k
// per bound, g = floor(10^e 2^-r) + 1 with r = floor_log2_pow10(e) - 125, so that
// 2^125 <= g < 2^126, of which these are the top 63 bits, for e = -31 ... 45 (generated with
// Python's exact fractions; the tests compare the writer with std::to_chars).
__extension__ using UInt128 = unsigned __int128;

constexpr int kMinE = -31;
constexpr std::uint64_t kG[] = {
    0x40e7599625a1fe7a, 0x51212ffbaf0a7e18, 0x65697bfa9acd1d9f,
    0x7ec3daf941806506, 0x4f3a68dbc8f03f24, 0x63090312bb2c4eed,
    0x7bcb43d769f762a8, 0x4d5f0a66a23a9da9, 0x60b6cd004ac94513,
    0x78e480405d7b9658, 0x4b8ed0283a6d3df7, 0x5e72843249088d75,
    0x760f253edb4ab0d2, 0x49c97747490eae83, 0x5c3bd5191b525a24,
    0x734aca5f6226f0ad, 0x480ebe7b9d58566c, 0x5a126e1a84ae6c07,
    0x709709a125da0709, 0x465e6604b7a84465, 0x57f5ff85e592557f,
    0x6df37f675ef6eadf, 0x44b82fa09b5a52cb, 0x55e63b88c230e77e,
    0x6b5fca6af2bd215e, 0x431bde82d7b634da, 0x53e2d6238da3c211,
    0x68db8bac710cb295, 0x4189374bc6a7ef9d, 0x51eb851eb851eb85,
    0x6666666666666666, 0x4000000000000000, 0x5000000000000000,
    0x6400000000000000, 0x7d00000000000000, 0x4e20000000000000,
    0x61a8000000000000, 0x7a12000000000000, 0x4c4b400000000000,
    0x5f5e100000000000, 0x7735940000000000, 0x4a817c8000000000,
    0x5d21dba000000000, 0x746a528800000000, 0x48c2739500000000,
    0x5af3107a40000000, 0x71afd498d0000000, 0x470de4df82000000,
    0x58d15e1762800000, 0x6f05b59d3b200000, 0x4563918244f40000,
    0x56bc75e2d6310000, 0x6c6b935b8bbd4000, 0x43c33c1937564800,
    0x54b40b1f852bda00, 0x69e10de76676d080, 0x422ca8b0a00a4250,
    0x52b7d2dcc80cd2e4, 0x6765c793fa10079d, 0x409f9cbc7c4a04c2,
    0x50c783eb9b5c85f2, 0x64f964e68233a76f, 0x7e37be2022c0914b,
    0x4ee2d6d415b85ace, 0x629b8c891b267182, 0x7b426fab61f00de3,
    0x4d0985cb1d3608ae, 0x604be73de4838ad9, 0x785ee10d5da46d90,
    0x4b3b4ca85a86c47a, 0x5e0a1fd271287598, 0x758ca7c70d7292fe,
    0x4977e8dc68679bdf, 0x5bd5e313828182d6, 0x72cb5bd86321e38c,
    0x47bf19673df52e37, 0x59aedfc10d7279c5,
};

int floor_log10_pow2(int q) { return static_cast<int>((q * 661971961083LL) >> 41); }
int floor_log10_three_quarters_pow2(int q) { return static_cast<int>((q * 661971961083LL - 274743187321LL) >> 41); }
int floor_log2_pow10(int e) { return static_cast<int>((e * 913124641741LL) >> 38); }

// g cp / 2^95, rounded to odd: the bound scaled by 10^-k, with a sticky bit.
std::uint32_t round_to_odd(std::uint64_t g, std::uint64_t cp) {
  const auto x = static_cast<std::uint64_t>((static_cast<UInt128>(g) * cp) >> 64);
  return static_cast<std::uint32_t>((x >> 31) | (((x & 0xffffffffu) + 0xffffffffu) >> 32));
}

struct Decimal {
  std::uint32_t digits;  // value = digits 10^exponent
  int exponent;
};

Decimal to_decimal(int q, std::uint32_t c) {
  const std::uint32_t out = c & 1u;  // odd c: the interval's bounds are not its own
  const std::uint64_t cb = static_cast<std::uint64_t>(c) << 2;
  const std::uint64_t cbr = cb + 2;
  std::uint64_t cbl;
  int k;
  if (c != (1u << 23) || q == -149) {  // (the smallest normal: subnormals below have its spacing)
    cbl = cb - 2;
    k = floor_log10_pow2(q);
  } else {  // at a power of two the interval below is half as wide
    cbl = cb - 1;
    k = floor_log10_three_quarters_pow2(q);
  }
  const int h = q + floor_log2_pow10(-k) + 33;
  const std::uint64_t g = kG[-k - kMinE] + 1;
  const std::uint32_t vb = round_to_odd(g, cb << h);
  const std::uint32_t vbl = round_to_odd(g, cbl << h);
  const std::uint32_t vbr = round_to_odd(g, cbr << h);
  const std::uint32_t s = vb >> 2;
  if (s >= 100) {  // one digit fewer, if a multiple of ten lies in the interval
    const std::uint32_t sp10 = 10 * static_cast<std::uint32_t>((s * 1717986919ULL) >> 34);
    const std::uint32_t tp10 = sp10 + 10;
    const bool upin = vbl + out <= sp10 << 2;
    const bool wpin = (tp10 << 2) + out <= vbr;
    if (upin != wpin) return {upin ? sp10 : tp10, k};
  }
  const std::uint32_t t = s + 1;
  const bool uin = vbl + out <= s << 2;
  const bool win = (t << 2) + out <= vbr;
  if (uin != win) return {uin ? s : t, k};
  const std::int64_t cmp = static_cast<std::int64_t>(vb) - (static_cast<std::int64_t>(s + t) << 1);  // the nearer
  return {cmp < 0 || (cmp == 0 && (s & 1u) == 0) ? s : t, k};
}

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

void put_pair(char* out, std::uint32_t r) { std::memcpy(out, kPairs + 2 * r, 2); }

// d (< 10^10) as ten digits with leading zeros: independent pieces, no chain of divisions.
void ten_digits(char* out, std::uint32_t d) {
  const std::uint32_t high = d / 100000000, low = d % 100000000;
  const std::uint32_t a = low / 10000, b = low % 10000;
  put_pair(out, high);
  put_pair(out + 2, a / 100), put_pair(out + 4, a % 100);
  put_pair(out + 6, b / 100), put_pair(out + 8, b % 100);
}

constexpr std::uint32_t kPowers10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};

int digit_count(std::uint32_t d) {  // from the bit length: log10(2) ~ 1233 / 4096
  const int guess = ((32 - __builtin_clz(d | 1)) * 1233) >> 12;
  return guess + (d >= kPowers10[guess]);
}

}  // namespace

char* shortest_float_text(char* out, float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  const std::uint32_t t = bits & ((1u << 23) - 1);
  const int bq = static_cast<int>((bits >> 23) & 0xff);
  // Inf, nan, zeros and subnormals: rare, and as to_chars writes them. (Below 1e-43 the
  // shortest decimal of a subnormal can be two digits shorter than Schubfach's: its
  // interval is wide against the value.)
  if (bq == 0xff || bq == 0) return std::to_chars(out, out + kFloatTextMax, value).ptr;
  const int mq = 150 - bq;  // -q
  const std::uint32_t c = (1u << 23) | t;
  Decimal d;
  if (0 < mq && mq < 24 && ((c >> mq) << mq) == c) d = {c >> mq, 0};  // an integer below 2^24
  else d = to_decimal(-mq, c);
  while (d.digits % 10 == 0) d.digits /= 10, ++d.exponent;
  const int n = digit_count(d.digits);
  const int e10 = d.exponent + n - 1;  // of the leading digit
  const int scientific = n + (n > 1) + 4;  // "d.ddde-07"; |e10| <= 45
  const int fixed = d.exponent >= 0 ? n + d.exponent : e10 >= 0 ? n + 1 : n - e10 + 1;
  if (fixed <= scientific && d.exponent > 0)  // zeros after the digits: to_chars's own rule there
    return std::to_chars(out, out + kFloatTextMax, value).ptr;
  char field[32] = {};  // the digits at field + 10 - n, and room for the fixed-size copies below
  ten_digits(field, d.digits);
  const char* digits = field + 10 - n;
  if (bits >> 31) *out++ = '-';
  if (fixed <= scientific) {
    if (d.exponent == 0) {  // ddd
      std::memcpy(out, digits, 16);
      return out + n;
    }
    if (e10 >= 0) {  // ddd.ddd
      std::memcpy(out, digits, 8);
      out[e10 + 1] = '.';
      std::memcpy(out + e10 + 2, digits + e10 + 1, 8);
      return out + n + 1;
    }
    std::memcpy(out, "0.000000", 8);  // 0.000ddd: at most four zeros, or scientific is shorter
    std::memcpy(out + 1 - e10, digits, 16);
    return out + n - e10 + 1;
  }
  out[0] = digits[0];  // d.ddde+xx
  out[1] = '.';
  std::memcpy(out + 2, digits + 1, 8);
  char* p = out + (n > 1 ? n + 1 : 1);
  p[0] = 'e';
  p[1] = e10 < 0 ? '-' : '+';
  put_pair(p + 2, static_cast<std::uint32_t>(e10 < 0 ? -e10 : e10));
  return p + 4;
}

}  // namespace carry::sandbox
