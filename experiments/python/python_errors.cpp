#include "python_errors.hpp"

#include <pthread.h>

#include "integrators/ode_system.hpp"

namespace stepwise::python {
namespace {

void cancel_on_signal(int) { request_cancel(); }

// Python handles signals on the main thread of the main interpreter only
bool on_main_thread() {
  static const pthread_t main_thread = pthread_self();  // the module is imported there
  return pthread_equal(pthread_self(), main_thread);
}

}  // namespace

LongCall::LongCall() {
  clear_cancel();
  if (!on_main_thread()) return;
  struct sigaction action {};
  action.sa_handler = cancel_on_signal;
  sigemptyset(&action.sa_mask);
  handling_ = sigaction(SIGINT, &action, &previous_) == 0;
}

LongCall::~LongCall() {
  if (handling_) sigaction(SIGINT, &previous_, nullptr);
  clear_cancel();
}

void register_errors(pybind11::module_& m) {
  on_main_thread();  // remember the importing thread
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("__doc__") =
      "stepwise: the C++ integrators, problems and experiments of the stepwise command line";
}

}  // namespace stepwise::python
