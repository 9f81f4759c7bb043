#pragma once
// The shortest decimal text that reads back as the same float: the bytes std::to_chars(first,
// last, float) writes (its plain overload: shortest, fixed or scientific, whichever is
// shorter, fixed on a tie), a few times cheaper. Telemetry writes 47 such numbers a row for
// paper_n6, and libstdc++'s to_chars was a tenth of carry's own time per step (issue 26).

namespace carry::sandbox {

/// The longest text ("-1.17549435e-38"), and the room that `out` needs: the text is put
/// together with fixed-size copies that may write past its end.
constexpr int kFloatTextMax = 15;
constexpr int kFloatTextRoom = 32;

/// Writes `value` at `out` (no terminator) and returns the end of the text.
char* shortest_float_text(char* out, float value);

}  // namespace carry::sandbox
