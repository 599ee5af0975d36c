#include "athletics/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace athletics {
namespace {

// A terminal is redrawn ten times a second; a log gets a line every five seconds.
constexpr double kTerminalInterval = 0.1;  // s
constexpr double kLogInterval = 5.0;       // s
constexpr int kBarWidth = 30;

std::string formatDuration(double seconds) {
  if (!std::isfinite(seconds)) return "--:--";
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

ProgressReporter::ProgressReporter(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

double ProgressReporter::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::update(double done, double total) {
  if (quiet_) return;
  const double wall = elapsed();
  if (lastPrint_ >= 0 && wall - lastPrint_ < (terminal_ ? kTerminalInterval : kLogInterval)) return;
  lastPrint_ = wall;
  const double fraction = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
  const double realTimeFactor = wall > 0 ? done / wall : 0;
  const double eta = realTimeFactor > 0 ? (total - done) / realTimeFactor : INFINITY;
  if (terminal_) {
    const int filled = static_cast<int>(fraction * kBarWidth);
    std::string bar(filled, '=');
    if (filled < kBarWidth) bar += '>' + std::string(kBarWidth - filled - 1, ' ');
    std::fprintf(stderr, "\r%s [%s] %6.2f/%.2f s  %5.1fx real time  ETA %s ", label_.c_str(), bar.c_str(), done, total,
                 realTimeFactor, formatDuration(eta).c_str());
  } else {
    std::fprintf(stderr, "%s: %.2f/%.2f s simulated (%3.0f%%), %.1fx real time, ETA %s\n", label_.c_str(), done, total,
                 100 * fraction, realTimeFactor, formatDuration(eta).c_str());
  }
  std::fflush(stderr);
}

void ProgressReporter::finish(const std::string& message) {
  if (quiet_) return;
  if (terminal_ && lastPrint_ >= 0) std::fputs("\r\033[K", stderr);
  std::fprintf(stderr, "%s: %s (%.1f s wall)\n", label_.c_str(), message.c_str(), elapsed());
}

}  // namespace athletics
