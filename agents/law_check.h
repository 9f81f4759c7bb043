#pragma once
// The one property every registered law must have, checked the same way for the built-in
// laws (tests/agents/test_law_registry.cpp), a law of the user's in C++ and a law written in
// Python: it is decentralized in the sense the code can check, its force a function of its
// own Measurement sequence alone, with no state shared between robots or hidden in the
// process.

#include <string>

namespace carry::agents {

/// Runs agents with the control law `law` and, unless empty, the avoidance law `avoidance`
/// on 200 ticks of random readings of their own, with every parameter at its default and
/// then each moved off it within its range: robot A alone; A and B ticked in turn, as a
/// team is; a copy of A made half-way. A's forces must not depend on B, nor the copy's on
/// the original, and every force must be finite. Returns what failed, one line each ("" when
/// nothing did). Throws std::invalid_argument for an unknown law.
std::string check_decentralized(const std::string& law, const std::string& avoidance = "");

}  // namespace carry::agents
