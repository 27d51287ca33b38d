#include "progress_bar.h"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>

namespace tauwalk::cli {
namespace {

constexpr auto kFirstDrawAfter = std::chrono::milliseconds(500);
constexpr auto kRedrawEvery = std::chrono::milliseconds(100);

}  // namespace

std::string FormatProgressLine(std::string_view phase, int done, int total,
                               std::string_view detail, int width) {
  const int n = std::max(total, 0);
  const int d = std::clamp(done, 0, n);
  const int cells = std::max(width, 1);
  const int filled = n == 0 ? cells : static_cast<int>(static_cast<long long>(d) * cells / n);
  return fmt::format("{:<10} [{}{}] {}/{} {}", phase, std::string(filled, '#'),
                     std::string(cells - filled, '-'), d, n, detail);
}

ProgressBar::ProgressBar(ProgressMode mode, std::FILE* out) : out_(out) {
  enabled_ = mode == ProgressMode::kAlways ||
             (mode == ProgressMode::kAuto && isatty(fileno(out)) == 1);
  immediate_ = mode == ProgressMode::kAlways;
  started_ = Clock::now();
  last_draw_ = started_ - kRedrawEvery;
}

ProgressBar::~ProgressBar() { Clear(); }

void ProgressBar::Update(std::string_view phase, int done, int total, std::string_view detail) {
  if (!enabled_) return;
  const Clock::time_point now = Clock::now();
  if (!immediate_ && now - started_ < kFirstDrawAfter) return;
  // A new stage and the end of one are always drawn; in between, no more than every kRedrawEvery.
  if (now - last_draw_ < kRedrawEvery && done < total && phase == phase_) return;
  last_draw_ = now;
  phase_ = phase;
  // "\r" back to the line's start, "\x1b[K" erases what a longer line left behind.
  fmt::print(out_, "\r{}\x1b[K", FormatProgressLine(phase, done, total, detail));
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::Clear() {
  if (!drawn_) return;
  fmt::print(out_, "\r\x1b[K");
  std::fflush(out_);
  drawn_ = false;
}

}  // namespace tauwalk::cli
