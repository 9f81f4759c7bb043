// b2Timer for Box2D's profile, declared with default visibility so that it is exported from
// programs and from the Python module, which is what makes Box2D's calls bind to it.
#pragma GCC visibility push(default)
#include <box2d/b2_timer.h>
#pragma GCC visibility pop

#include "sandbox/simulation/box2d_timer.h"

#include <time.h>

#if !defined(__linux__)
#error "b2Timer's members are Box2D's for Linux"
#endif

#include <cstdlib>
#include <cstring>

bool carry::sandbox::detail::box2d_profile_timed() {
  static const bool timed = [] {
    const char* v = std::getenv("CARRY_BOX2D_PROFILE");
    return v && *v && std::strcmp(v, "0") != 0;
  }();
  return timed;
}

b2Timer::b2Timer() { Reset(); }

// The members Box2D declares for Linux, holding whole seconds and microseconds.
void b2Timer::Reset() {
  m_start_sec = m_start_usec = 0;
  if (!carry::sandbox::detail::box2d_profile_timed()) return;
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  m_start_sec = static_cast<unsigned long long>(t.tv_sec);
  m_start_usec = static_cast<unsigned long long>(t.tv_nsec / 1000);
}

float b2Timer::GetMilliseconds() const {
  if (!carry::sandbox::detail::box2d_profile_timed()) return 0.0f;
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  const double us = (static_cast<double>(t.tv_sec) - static_cast<double>(m_start_sec)) * 1e6 +
                    (static_cast<double>(t.tv_nsec / 1000) - static_cast<double>(m_start_usec));
  return static_cast<float>(us / 1000.0);
}
