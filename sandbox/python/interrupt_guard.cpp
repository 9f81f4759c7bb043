#include "sandbox/python/interrupt_guard.h"

#include <pybind11/pybind11.h>

namespace carry::python {

namespace {

std::atomic<bool> g_interrupted{false};

void on_sigint(int) { g_interrupted.store(true); }

bool on_main_thread() {
  auto threading = pybind11::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  if (!on_main_thread()) return;
  struct sigaction sa {};
  sa.sa_handler = on_sigint;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a sweep's waitpid returns and sees the flag
  installed_ = sigaction(SIGINT, &sa, &previous_) == 0;
}

InterruptGuard::~InterruptGuard() {
  if (installed_) sigaction(SIGINT, &previous_, nullptr);
}

const std::atomic<bool>* InterruptGuard::flag() const { return &g_interrupted; }

void InterruptGuard::finish() {
  if (installed_) sigaction(SIGINT, &previous_, nullptr);
  installed_ = false;
  if (!g_interrupted.exchange(false)) return;
  PyErr_SetInterrupt();                               // as if SIGINT came now, to Python's handler
  if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
}

}  // namespace carry::python
