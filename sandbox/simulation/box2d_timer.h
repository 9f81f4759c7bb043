#pragma once
// Box2D's own clock. b2World::Step times its phases for b2World::GetProfile() with about a
// dozen b2Timer reads of the clock per step: on this project's virtual machines a fifth of a
// paper_n6 run (docs/performance.md). carry reads no profile, so box2d_timer.cpp defines
// b2Timer itself: in a process that links carry's simulation library, Box2D's calls to it
// bind to this one (Debian's libbox2d calls its timer through its PLT), which reads no clock
// and times 0 ms, unless the environment variable CARRY_BOX2D_PROFILE is set (and not "0"),
// when it times with the monotonic clock. Nothing Box2D simulates depends on its timer.

namespace carry::sandbox::detail {

/// Whether Box2D's profile is timed (CARRY_BOX2D_PROFILE), read when carry is loaded. World calls it,
/// which also links box2d_timer.cpp's b2Timer into every program that makes a World.
bool box2d_profile_timed();

}  // namespace carry::sandbox::detail
