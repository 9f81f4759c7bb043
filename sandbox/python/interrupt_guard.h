#pragma once
// Ctrl-C during a long call from Python (a run, a sweep, many steps). While the call
// runs without the GIL, SIGINT sets a flag that the loop, the run or the sweep's
// workers (forked, they inherit the handler) read as carry's CLI reads its own;
// afterwards Python's handler is back and gets the signal, which raises
// KeyboardInterrupt once the outputs are whole.

#include <atomic>
#include <csignal>

namespace carry::python {

class InterruptGuard {
 public:
  /// Installs the handler when called on Python's main thread (elsewhere Python
  /// keeps its own, and the call is not interruptible). Needs the GIL.
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// The flag to hand to RunOptions::stop and SweepOptions::stop.
  const std::atomic<bool>* flag() const;
  bool interrupted() const { return flag()->load(); }
  /// Puts Python's handler back and, if SIGINT came, passes it on to Python: throws
  /// pybind11::error_already_set (KeyboardInterrupt, or what the user's handler raised).
  /// Needs the GIL.
  void finish();

 private:
  bool installed_ = false;
  struct sigaction previous_ {};
};

}  // namespace carry::python
