// The realism judgement: a run's figures next to what people measurably do
// (shared/reference/human-locomotion-data.md, "§" below is its section), each with the human range
// it is judged against, the row of that file the range comes from, and whether it falls within.
//
// Figures are judged as metrics.json holds them (rounded by tauwalk::Round6), so a table made
// during a run and one made later from the run's files (`tauwalk realism DIR`) are the same.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tauwalk/eval/animation_metrics.h"
#include "tauwalk/eval/metrics.h"

namespace tauwalk::eval {

enum class RealismStatus {
  kWithin,         // The figure lies within the human range.
  kOutside,        // It lies outside.
  kNotApplicable,  // The run has nothing to measure (no crossing, not posed, no body height).
};
// "within", "outside", "n/a".
const char* RealismStatusName(RealismStatus status);

// The human range a figure is judged against, in the units it is shown in.
struct HumanRange {
  double lo = 0.0;        // Lowest value within. [unit of the row]
  double hi = 0.0;        // Highest value within. [unit of the row] [>= lo]
  bool hi_open = false;   // hi itself is outside ("< 1 mm").
  std::string reference;  // The range as people read it: "1.27–1.46 m/s".
  std::string source;     // The row of human-locomotion-data.md (or DESIGN.md) it comes from.
};

// Values this close to a range's end count as on it (the files round to 1e-6). [unit of the row]
inline constexpr double kRealismRangeSlack = 1e-9;

struct RealismRow {
  std::string figure;  // "Walking speed".
  std::string unit;    // "m/s", "%", "°", "H"; empty for a plain number.
  int decimals = 0;    // Of the measured value as shown. [>= 0]
  // The measured value in `unit` (a fraction 0.61 is 61 for "%"); nothing when the run has
  // nothing to measure. [unit]
  std::optional<double> value;
  std::string measured;  // The value as shown: "1.35 m/s", "61.2 %", "64.1°", "0.80"; "-" if none.
  HumanRange range;
  RealismStatus status = RealismStatus::kNotApplicable;
};

// One actor's judged figures, always the same rows in the same order.
struct RealismTable {
  std::string actor;  // The actor's scene id.
  int within = 0;     // Rows within their range.
  int judged = 0;     // Rows that had something to measure (within or outside).
  std::vector<RealismRow> rows;
  // The figures outside their range, in row order.
  std::vector<std::string> OutsideFigures() const;
};

// Judges one actor: `actor` its locomotion figures, `animation` its posed figures (nullptr when it
// was not posed: those rows are n/a), `body_height_m` its body height [m] (nothing: the step length
// / height row is n/a).
RealismTable JudgeRealism(const ActorMetrics& actor, const AnimationMetrics* animation,
                          std::optional<double> body_height_m);

// Judges every actor of a run, in the order of `metrics.actors`. `animation[i]` holds actor i's
// posed figures when it was posed (shorter or empty: the others were not); `body_heights_m[i]` its
// body height (shorter or empty: unknown). [m]
std::vector<RealismTable> JudgeRealism(
    const RunMetrics& metrics, const std::vector<std::optional<AnimationMetrics>>& animation,
    const std::vector<std::optional<double>>& body_heights_m);

}  // namespace tauwalk::eval
