#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace tsm::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void OnInterrupt(int) { g_stop.store(true); }

}  // namespace

Progress::Progress(std::string unit)
    : unit_(std::move(unit)), tty_(isatty(STDERR_FILENO) != 0), start_(Clock::now()) {}

void Progress::operator()(std::uint64_t done, std::uint64_t total) {
  if (!tty_) return;
  const auto now = Clock::now();
  if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start_).count();
  const double rate = s > 0.0 ? static_cast<double>(done) / s : 0.0;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * std::min(done, total) / total) : width;
  std::fprintf(stderr, "\r[%s%s] %llu/%llu  %.1f %s/s  ETA %.0f s ",
               std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), rate,
               unit_.c_str(),
               rate > 0.0 && total > done ? static_cast<double>(total - done) / rate : 0.0);
  if (done == total) std::fprintf(stderr, "\n");
}

std::function<void(int, int)> Progress::Callback() {
  return [this](int done, int total) {
    (*this)(static_cast<std::uint64_t>(done), static_cast<std::uint64_t>(total));
  };
}

InterruptGuard::InterruptGuard() {
  g_stop.store(false);
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>& InterruptGuard::flag() const { return g_stop; }

}  // namespace tsm::cli
