#include "interruptible.h"

#include <algorithm>
#include <chrono>

namespace py = pybind11;

namespace tsm::python {

void RaiseInterrupted() {
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

Interruptible::Interruptible(py::object progress) : progress_(std::move(progress)) {}

std::function<void(std::uint64_t, std::uint64_t)> Interruptible::Progress(std::string unit) {
  return [this, unit = std::move(unit)](std::uint64_t done, std::uint64_t total) {
    const std::lock_guard<std::mutex> lock(mutex_);
    state_ = {unit, done, total, true};
  };
}

std::function<void(int, int)> Interruptible::IntProgress(std::string unit) {
  auto f = Progress(std::move(unit));
  return [f](int done, int total) {
    f(static_cast<std::uint64_t>(std::max(done, 0)),
      static_cast<std::uint64_t>(std::max(total, 0)));
  };
}

void Interruptible::Finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  finished_.notify_all();
}

void Interruptible::Poll() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!finished_.wait_for(lock, std::chrono::milliseconds(50), [this] { return done_; })) {
    lock.unlock();
    {
      const py::gil_scoped_acquire gil;
      Deliver();
    }
    lock.lock();
  }
}

void Interruptible::Deliver() {
  if (python_error_) return;
  try {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    State s;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      s = state_;
      state_.changed = false;
    }
    if (s.changed && !progress_.is_none()) progress_(s.done, s.total, s.unit);
  } catch (py::error_already_set& e) {
    python_error_.emplace(std::move(e));
    stop_ = true;
  }
}

}  // namespace tsm::python
