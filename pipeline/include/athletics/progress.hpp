// Progress of long work: a bar with simulated time, real-time factor and ETA on a terminal,
// plain periodic lines otherwise (logs, make -j, CI).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace athletics {

class ProgressReporter {
 public:
  // `label` starts every line (e.g. "sim stand"); output goes to stderr.
  explicit ProgressReporter(std::string label, bool quiet = false);
  // Simulated (or otherwise counted) progress `done` of `total`, in seconds of shot time.
  void update(double done, double total);
  // Ends the bar with a final line.
  void finish(const std::string& message);

 private:
  double elapsed() const;
  std::string label_;
  bool quiet_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  double lastPrint_ = -1;  // wall seconds of the last line
};

}  // namespace athletics
