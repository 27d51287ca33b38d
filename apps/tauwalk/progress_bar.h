// A one-line progress bar on stderr for long runs: redrawn in place, at most ten times a second,
// and only once a run has taken half a second (short runs never show one). Off unless stderr is a
// terminal, or when asked to be quiet; `--progress` forces it on.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace tauwalk::cli {

enum class ProgressMode { kAuto, kAlways, kNever };

// One line of the bar: "simulating [######--------------]  12/40 actors done · 35.2 s
// simulated". `done` is clamped to [0, total]; the bar is `width` cells.
std::string FormatProgressLine(std::string_view phase, int done, int total,
                               std::string_view detail, int width = 24);

class ProgressBar {
 public:
  explicit ProgressBar(ProgressMode mode, std::FILE* out = stderr);
  ~ProgressBar();  // Clears the line.
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // Shows `phase` with `done` of `total` and a detail: drawn when the stage changes or ends, else
  // at most ten times a second.
  void Update(std::string_view phase, int done, int total, std::string_view detail);
  // Clears the line (before the summary is printed).
  void Clear();

  bool enabled() const { return enabled_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::FILE* out_;
  bool enabled_ = false;
  bool immediate_ = false;  // Forced on: drawn from the start.
  bool drawn_ = false;
  std::string phase_;  // The stage last drawn.
  Clock::time_point started_;
  Clock::time_point last_draw_;
};

}  // namespace tauwalk::cli
