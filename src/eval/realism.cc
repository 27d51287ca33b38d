#include "tauwalk/eval/realism.h"

#include <fmt/core.h>

#include <cmath>
#include <string_view>
#include <utility>

#include "tauwalk/core/rounding.h"

namespace tauwalk::eval {
namespace {

// One figure and the human range it is judged against.
struct Check {
  const char* figure;
  const char* unit;
  int decimals;
  double scale;  // Value as shown = value as measured x scale (0.61 -> 61 %).
  double lo;
  double hi;
  bool hi_open;
  const char* reference;
  const char* source;
};

// A figure as metrics.json holds it: rounded to 1e-6, nothing when it is not finite (written as
// null there).
std::optional<double> Figure(double x) {
  const double rounded = Round6(x);
  if (!std::isfinite(rounded)) return std::nullopt;
  return rounded;
}

std::optional<double> Figure(const AnimationMetrics* a, double AnimationMetrics::*field) {
  if (a == nullptr) return std::nullopt;
  return Figure(a->*field);
}

// The mean of a summary, or nothing when it summarises nothing.
std::optional<double> Mean(const Summary& s) {
  if (s.count < 1) return std::nullopt;
  return Figure(s.mean);
}

std::optional<double> Ratio(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || !(*b > 0.0)) return std::nullopt;
  return *a / *b;
}

RealismRow MakeRow(const Check& check, std::optional<double> value) {
  RealismRow row;
  row.figure = check.figure;
  row.unit = check.unit;
  row.decimals = check.decimals;
  row.measured = "-";
  row.range = {check.lo, check.hi, check.hi_open, check.reference, check.source};
  if (!value || !std::isfinite(*value)) return row;
  const double shown = *value * check.scale;
  row.value = shown;
  // "1.35 m/s", "61.2 %", but "64.1°" and a bare "0.80".
  const std::string_view unit(check.unit);
  const char* separator = (unit.empty() || unit == "°") ? "" : " ";
  row.measured = fmt::format("{:.{}f}{}{}", shown, check.decimals, separator, unit);
  const bool above = check.hi_open ? shown >= check.hi : shown > check.hi + kRealismRangeSlack;
  row.status = (shown < check.lo - kRealismRangeSlack || above) ? RealismStatus::kOutside
                                                                : RealismStatus::kWithin;
  return row;
}

}  // namespace

const char* RealismStatusName(RealismStatus status) {
  switch (status) {
    case RealismStatus::kWithin:
      return "within";
    case RealismStatus::kOutside:
      return "outside";
    case RealismStatus::kNotApplicable:
      return "n/a";
  }
  return "n/a";
}

std::vector<std::string> RealismTable::OutsideFigures() const {
  std::vector<std::string> outside;
  for (const RealismRow& row : rows) {
    if (row.status == RealismStatus::kOutside) outside.push_back(row.figure);
  }
  return outside;
}

RealismTable JudgeRealism(const ActorMetrics& actor, const AnimationMetrics* animation,
                          std::optional<double> body_height_m) {
  const AnimationMetrics* a = animation;
  // Negated as read (a 0 stays -0, as the tables have always shown it).
  std::optional<double> hip_extension = Figure(a, &AnimationMetrics::hip_angle_min_deg);
  if (hip_extension) *hip_extension = -*hip_extension;
  const std::optional<double> joints_inside =
      a != nullptr ? std::optional<double>(static_cast<double>(a->joints_inside.size()))
                   : std::nullopt;
  const std::optional<double> height = body_height_m ? Figure(*body_height_m) : std::nullopt;
  // Ranges, references and sources: human-locomotion-data.md (§ = its section), DESIGN.md.
  const std::pair<Check, std::optional<double>> checks[] = {
      {{"Walking speed", "m/s", 2, 1.0, 1.27, 1.46, false, "1.27–1.46 m/s",
        "§3 Comfortable gait speed (Bohannon 1997)"},
       Figure(actor.gait.speed_mps)},
      {{"Cadence", "steps/min", 1, 1.0, 108.0, 126.0, false, "117 ± 9 steps/min",
        "§3 Self-selected cadence (PMC10851523)"},
       Figure(actor.gait.cadence_steps_per_min)},
      {{"Step length / body height", "H", 3, 1.0, 0.41, 0.45, false, "0.41–0.45 H",
        "§3 Step length / height (secondary sources)"},
       Ratio(Figure(actor.gait.step_length_median_m), height)},
      {{"Stance (footsteps)", "%", 1, 100.0, 59.0, 65.0, false, "~60 % (59–65 %)",
        "§3 Stance/swing split; Stance % vs speed (Kirtley; Perry; Adams & Victor)"},
       Figure(actor.gait.stance_fraction)},
      {{"Double support (footsteps)", "%", 1, 100.0, 20.0, 25.0, false, "20–24 % (to 25 %)",
        "§3 Stance/swing split; double support (Kirtley; Perry; Adams & Victor)"},
       Figure(actor.gait.double_support_fraction)},
      {{"Stance (posed contacts)", "%", 1, 100.0, 59.0, 65.0, false, "~60 % (59–65 %)",
        "§3 Stance/swing split; Stance % vs speed (Kirtley; Perry; Adams & Victor)"},
       Figure(a, &AnimationMetrics::stance_fraction)},
      {{"Double support (posed contacts)", "%", 1, 100.0, 20.0, 25.0, false, "20–24 % (to 25 %)",
        "§3 Stance/swing split; double support (Kirtley; Perry; Adams & Victor)"},
       Figure(a, &AnimationMetrics::double_support_fraction)},
      {{"Minimum toe clearance in normal swing", "cm", 2, 100.0, 1.4, 2.4, false, "1.9 ± 0.5 cm",
        "§3 Minimum toe clearance in swing (Moosabhoy & Gard 2006)"},
       Figure(a, &AnimationMetrics::min_toe_clearance_m)},
      {{"Lead crossing fraction", "", 2, 1.0, 0.75, 0.85, false, "0.80 ± 0.05",
        "§1 Lead foot over the obstacle at ~80% of its swing (Sparrow et al. 1996, as assumed by "
        "Gillies & Dodgson)"},
       Mean(actor.lead_fraction)},
      {{"Trail crossing fraction", "", 2, 1.0, 0.30, 0.40, false, "0.35 ± 0.05",
        "§1 Lead foot over the obstacle at ~80% of its swing (trail ~35%; Sparrow et al. 1996)"},
       Mean(actor.trail_fraction)},
      {{"Lead toe clearance over obstacles (posed)", "m", 3, 1.0, 0.15, 0.18, false, "0.15–0.18 m",
        "§1 Lead toe clearance (Kuo et al. 2022) and the derived check"},
       a != nullptr ? Mean(a->lead_clearance_m) : std::nullopt},
      {{"Trail toe clearance over obstacles (posed)", "m", 3, 1.0, 0.13, 0.15, false, "0.13–0.15 m",
        "§1 Trail toe clearance (Kuo et al. 2022)"},
       a != nullptr ? Mean(a->trail_clearance_m) : std::nullopt},
      {{"Hip peak flexion", "°", 1, 1.0, 20.0, 30.0, false, "20–30°",
        "§3 Hip angle (podiapaedia; physio-pedia)"},
       Figure(a, &AnimationMetrics::hip_flexion_max_deg)},
      {{"Hip peak extension", "°", 1, 1.0, 5.0, 15.0, false, "~10° (5–15°)",
        "§3 Hip angle (podiapaedia; physio-pedia)"},
       hip_extension},
      {{"Knee flexion in loading", "°", 1, 1.0, 15.0, 20.0, false, "15–20°",
        "§3 Knee angle (podiapaedia; physio-pedia)"},
       Figure(a, &AnimationMetrics::knee_loading_peak_deg)},
      {{"Knee peak flexion in swing", "°", 1, 1.0, 60.0, 70.0, false, "60–70°",
        "§3 Knee angle (podiapaedia; physio-pedia)"},
       Figure(a, &AnimationMetrics::knee_swing_peak_deg)},
      {{"Knee least flexion (hyperextension)", "°", 1, 1.0, 0.0, 5.0, false, "0–5°, never below 0",
        "§3 Knee angle (~0–5° at contact)"},
       Figure(a, &AnimationMetrics::knee_min_deg)},
      {{"Ankle plantarflexion at toe-off", "°", 1, 1.0, 20.0, 25.0, false, "20–25°",
        "§3 Ankle angle (podiapaedia; physio-pedia)"},
       Figure(a, &AnimationMetrics::ankle_toe_off_plantarflexion_deg)},
      {{"Foot skate per contact, max", "mm", 2, 1.0, 0.0, 1.0, true, "< 1 mm",
        "the realism issue (DESIGN.md: zero foot skate)"},
       a != nullptr ? Figure(a->skate_mm.max) : std::nullopt},
      {{"Joints inside obstacles", "", 0, 1.0, 0.0, 0.0, false, "none",
        "the realism issue (no joint inside an obstacle)"},
       joints_inside},
  };
  RealismTable table;
  table.actor = actor.id;
  for (const auto& [check, value] : checks) {
    table.rows.push_back(MakeRow(check, value));
    const RealismStatus status = table.rows.back().status;
    if (status == RealismStatus::kNotApplicable) continue;
    ++table.judged;
    if (status == RealismStatus::kWithin) ++table.within;
  }
  return table;
}

std::vector<RealismTable> JudgeRealism(
    const RunMetrics& metrics, const std::vector<std::optional<AnimationMetrics>>& animation,
    const std::vector<std::optional<double>>& body_heights_m) {
  std::vector<RealismTable> tables;
  tables.reserve(metrics.actors.size());
  for (std::size_t i = 0; i < metrics.actors.size(); ++i) {
    const AnimationMetrics* posed =
        i < animation.size() && animation[i].has_value() ? &*animation[i] : nullptr;
    const std::optional<double> height =
        i < body_heights_m.size() ? body_heights_m[i] : std::nullopt;
    tables.push_back(JudgeRealism(metrics.actors[i], posed, height));
  }
  return tables;
}

}  // namespace tauwalk::eval
