#pragma once
// How the module's calls behave as Python calls: C++ runs without the GIL,
// Ctrl-C cancels it (KeyboardInterrupt), and the library's exceptions become
// Python's: std::invalid_argument (UsageError, a located file error) is
// ValueError, std::runtime_error (a solver failure) is RuntimeError.

#include <pybind11/pybind11.h>

#include <csignal>

namespace stepwise::python {

// For the length of a long call: the GIL released and, on Python's main
// thread, SIGINT cancelling the run (request_cancel(); every evaluation then
// throws Cancelled, which leaves as KeyboardInterrupt).  Python's own handler
// is put back at the end.
class LongCall {
 public:
  LongCall();
  ~LongCall();
  LongCall(const LongCall&) = delete;
  LongCall& operator=(const LongCall&) = delete;

 private:
  bool handling_ = false;
  struct sigaction previous_ {};
  pybind11::gil_scoped_release release_;
};

void register_errors(pybind11::module_& m);

}  // namespace stepwise::python
