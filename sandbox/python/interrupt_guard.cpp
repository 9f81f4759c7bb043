#include "sandbox/python/interrupt_guard.h"

#include <pybind11/pybind11.h>
#include <pthread.h>

namespace carry::python {

namespace {

std::atomic<bool> g_interrupted{false};

void on_sigint(int) { g_interrupted.store(true); }

// Python's main thread, asked of its threading module once (and again in a forked child,
// where the forking thread is the main one): asking at every step(n) cost a few
// microseconds a call, most of the cost of stepping in short pieces. Called with the GIL.
bool g_main_known = false;
unsigned long g_main_ident = 0;

bool on_main_thread() {
  if (!g_main_known) {
    static const int reset_in_child = pthread_atfork(nullptr, nullptr, [] { g_main_known = false; });
    (void)reset_in_child;
    g_main_ident = pybind11::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
    g_main_known = true;
  }
  return PyThread_get_thread_ident() == g_main_ident;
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
