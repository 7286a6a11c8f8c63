#pragma once
// A long library call from Python: it runs on a worker thread with the GIL
// released while the calling thread, every 50 ms, checks for Ctrl-C and
// hands the latest progress to the Python callback. So the callback always
// runs on the caller's thread, other Python threads run meanwhile, and a
// KeyboardInterrupt (or an exception from the callback) sets the stop flag
// the library polls, waits for the call to end cleanly and is then raised.
#include <pybind11/pybind11.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace tsm::python {

/// Raises KeyboardInterrupt: for a library result that says it was stopped,
/// which only Run's own pending interrupt can cause.
[[noreturn]] void RaiseInterrupted();

class Interruptible {
 public:
  /// `progress`: None or a callable (done: int, total: int, unit: str).
  explicit Interruptible(pybind11::object progress);

  /// The flag the library polls.
  const std::atomic<bool>& stop() const { return stop_; }
  /// A thread-safe (done, total) callback for the library, counting `unit`.
  std::function<void(std::uint64_t, std::uint64_t)> Progress(std::string unit);
  /// The same for the library's (int, int) callbacks.
  std::function<void(int, int)> IntProgress(std::string unit);

  /// Runs work() as described above; returns its value, rethrows its
  /// exception, or raises the pending Python error (KeyboardInterrupt).
  template <class Work>
  auto Run(Work&& work) -> decltype(work()) {
    std::optional<decltype(work())> result;
    std::exception_ptr error;
    {
      pybind11::gil_scoped_release release;
      std::thread worker([&] {
        try {
          result.emplace(work());
        } catch (...) {
          error = std::current_exception();
        }
        Finish();
      });
      Poll();
      worker.join();
    }
    Deliver();
    if (python_error_) {
      pybind11::error_already_set e = std::move(*python_error_);
      python_error_.reset();
      throw e;
    }
    if (error) std::rethrow_exception(error);
    return std::move(*result);
  }

 private:
  struct State {
    std::string unit;
    std::uint64_t done = 0, total = 0;
    bool changed = false;
  };
  void Finish();   ///< on the worker, at its end
  void Poll();     ///< without the GIL, until the worker is done
  void Deliver();  ///< with the GIL: signals, then the progress callback

  pybind11::object progress_;
  std::atomic<bool> stop_{false};
  bool done_ = false;  ///< under mutex_
  std::mutex mutex_;
  std::condition_variable finished_;
  State state_;
  std::optional<pybind11::error_already_set> python_error_;
};

}  // namespace tsm::python
