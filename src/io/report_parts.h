// Internal to report.html (report_html.cc): the text, number and chart helpers its sections share,
// and the per-actor sections kept in their own files (report_side_view.cc, report_timeline.cc).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/io/report_html.h"
#include "tauwalk/sim/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::io::report {

// `text` with & < > " ' replaced by entities.
std::string Escape(std::string_view text);
// A number for people: fixed decimals, "-" when not finite, never "-0.00". The one number
// formatter of the page: every coordinate and figure goes through it, so the bytes do not depend on
// the locale or on shortest-round-trip printing.
std::string Fixed(double x, int decimals);
// A chart coordinate in screen pixels, to 0.1 px.
inline std::string Px(double px) { return Fixed(px, 1); }
bool Finite(const Vec2& p);
// Code points in UTF-8 `text`: a label's width in characters (τ is one character of two bytes).
std::size_t CodePoints(std::string_view text);
// The obstacle's scene id ("?" for an id the world does not have), not escaped.
std::string ObstacleName(const world::World& world, ObstacleId id);
// The actor colours of the map, cycled by index; also the line colours of the charts.
const char* ActorColour(std::size_t index);

// How many actors, from the first, get side views and time lines (options.detailed_actors).
std::size_t DetailedActors(const sim::RunRecord& run, const ReportOptions& options);

// A plot area in screen pixels: data x in [x0, x1] drawn from `left` over `width` to the right,
// data y in [y0, y1] drawn from the bottom (`top` + `height`) up.
struct Chart {
  double left = 0.0, top = 0.0, width = 1.0, height = 1.0;  // [px]
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;            // [data units]
  double X(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double Y(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
  double bottom() const { return top + height; }
  double right() const { return left + width; }
};

// A round tick spacing (1, 2 or 5 times a power of ten) giving about `ticks` ticks over `span`.
double NiceStep(double span, int ticks);
// The decimals that write every multiple of `step` exactly (0.5 -> 1, 0.25 -> 2, 2 -> 0).
int TickDecimals(double step);

// Tick marks and labels every `step` along the chart's bottom edge (x) or left edge (y), the
// labels with `decimals` decimals, and the axis title `title` (plain text, escaped here) centred
// below (x) or written up the left side (y). Class "axis" for the lines, "tick" for the numbers.
void AppendXAxis(std::string& out, const Chart& c, double step, int decimals,
                 std::string_view title);
void AppendYAxis(std::string& out, const Chart& c, double step, int decimals,
                 std::string_view title);

// The page's "Crossings, seen from the side" section: one side view per crossing of the detailed
// actors (report_side_view.cc).
void AppendSideViews(std::string& out, const world::World& world, const sim::RunRecord& run,
                     const eval::RunMetrics& metrics, const ReportOptions& options);

// The page's "Time lines" section: one chart per detailed actor (report_timeline.cc).
void AppendTimelines(std::string& out, const world::World& world, const sim::RunRecord& run,
                     const eval::RunMetrics& metrics, const ReportOptions& options);

// The CSS of both sections, for the page's <style> (their classes are prefixed by the section's
// svg class, so that the map's rules, which apply page-wide, do not reach them).
extern const char* const kDetailStyle;

}  // namespace tauwalk::io::report
