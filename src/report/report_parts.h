// Internal to report.html (report_html.cc): the text, number and chart helpers its sections share,
// and the per-actor sections kept in their own files (report_side_view.cc, report_timeline.cc).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "tauwalk/core/id.h"
#include "tauwalk/core/vec.h"
#include "tauwalk/eval/metrics.h"
#include "tauwalk/report/chart.h"
#include "tauwalk/report/report_html.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::report::parts {

// The chart helpers report.html shares with other SVG in its style (tauwalk/report/chart.h).
using chart::AppendXAxis;
using chart::AppendYAxis;
using chart::Chart;
using chart::CodePoints;
using chart::Escape;
using chart::Fixed;
using chart::kCharPx;
using chart::kLinePx;
using chart::LayOutLegend;
using chart::Legend;
using chart::NiceStep;
using chart::Px;
using chart::TickDecimals;

// The obstacle's scene id ("?" for an id the world does not have), not escaped.
std::string ObstacleName(const world::World& world, ObstacleId id);
// The actor colours of the map, cycled by index; also the line colours of the charts.
inline const char* ActorColour(std::size_t index) { return chart::LineColour(index); }

// How many actors, from the first, get side views and time lines (options.detailed_actors).
std::size_t DetailedActors(const record::RunRecord& run, const ReportOptions& options);

// The page's "Crossings, seen from the side" section: one side view per crossing of the detailed
// actors (report_side_view.cc).
void AppendSideViews(std::string& out, const world::World& world, const record::RunRecord& run,
                     const eval::RunMetrics& metrics, const ReportOptions& options);

// The page's "Time lines" section: one chart per detailed actor (report_timeline.cc).
void AppendTimelines(std::string& out, const world::World& world, const record::RunRecord& run,
                     const eval::RunMetrics& metrics, const ReportOptions& options);

// The CSS of both sections, for the page's <style> (their classes are prefixed by the section's
// svg class, so that the map's rules, which apply page-wide, do not reach them).
std::string DetailStyle();

}  // namespace tauwalk::report::parts
