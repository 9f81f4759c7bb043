// b2Timer for Box2D's profile, declared with default visibility so that it is exported from
// programs and from the Python module, which is what makes Box2D's calls bind to it.
#if !defined(__linux__)
#error "b2Timer's members are Box2D's for Linux"
#endif

#pragma GCC visibility push(default)
#include <box2d/b2_timer.h>
#pragma GCC visibility pop

#include "sandbox/simulation/box2d_timer.h"

#include <time.h>

#include <cstdlib>
#include <cstring>

namespace {

bool read_setting() {
  const char* v = std::getenv("CARRY_BOX2D_PROFILE");
  return v && *v && std::strcmp(v, "0") != 0;
}

// Read when the program (or the Python module) is loaded, before any b2World can step: a
// plain flag, not a function-local static, since Box2D asks about a dozen times a step.
const bool timed = read_setting();

}  // namespace

bool carry::sandbox::detail::box2d_profile_timed() { return timed; }

b2Timer::b2Timer() {
  if (timed) Reset();
}

// The members Box2D declares for Linux, holding whole seconds and microseconds; untimed,
// they are never read.
void b2Timer::Reset() {
  if (!timed) return;
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  m_start_sec = static_cast<unsigned long long>(t.tv_sec);
  m_start_usec = static_cast<unsigned long long>(t.tv_nsec / 1000);
}

float b2Timer::GetMilliseconds() const {
  if (!timed) return 0.0f;
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  const double us = (static_cast<double>(t.tv_sec) - static_cast<double>(m_start_sec)) * 1e6 +
                    (static_cast<double>(t.tv_nsec / 1000) - static_cast<double>(m_start_usec));
  return static_cast<float>(us / 1000.0);
}
