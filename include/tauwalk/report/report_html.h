// report.html (docs/formats.md): one self-contained page that shows a person what the actors of a
// run did and why: a title block, a top-down map drawn to scale (obstacles coloured by what was
// done with them, routes, every footprint, the decisions), a side view of each crossing, a time
// line per actor (τ of the obstacles ahead, footfalls, decisions), the realism tables and the
// SteerBench scores. Inline SVG and CSS only: no script, no external file, no URL.
#pragma once

#include <string>
#include <vector>

#include "tauwalk/eval/metrics.h"
#include "tauwalk/eval/realism.h"
#include "tauwalk/eval/steerbench.h"
#include "tauwalk/perception/perception.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/world/world.h"

namespace tauwalk::report {

struct ReportOptions {
  // Decision labels are drawn on the map for the first this many actors only (a crowd's labels
  // would cover the map and bloat the file). [>= 0]
  int labelled_actors = 20;
  // Full realism tables for the first this many actors; the others get one tally line each. [>= 0]
  int detailed_realism_actors = 20;
  // Side views of the crossings and time lines for the first this many actors only (a few kB
  // each; the page says when actors were left out). [>= 0]
  int detailed_actors = 20;
  // How far ahead the actors saw: a time line's τ starts when an obstacle comes this close
  // (SimConfig::perception.range_m of the run). [m] [> 0]
  double view_range_m = perception::PerceptionConfig().range_m;
  // At most this many footprint marks: actors get a mark per footstep, in order, while the total
  // stays within it; the rest show the path their feet walked as one line. 50000 marks are about
  // 3 MB, so that a run of 1000 actors stays under 5 MB. [>= 0]
  int max_footprints = 50000;
  // The map's scale. [px per m] [> 0]; the map is at most max_map_px wide or tall at this scale,
  // else it is scaled down to fit (the scale bar says the scale used).
  double px_per_m = 40.0;
  double max_map_px = 1800.0;
};

// The page, as UTF-8 bytes. Same input, same bytes: fixed number formatting (coordinates in the
// map rounded to 1 cm, in the charts to 0.1 px), no time stamps, no locale. Text from the scene
// (ids) is HTML-escaped. Obstacles are named by their scene id; metrics are matched to the run's
// actors by id. `steerbench` (nullptr: no scores section) and `realism` (empty: no realism section)
// are laid out as given. Never throws.
//
// The map is a view from above (from +Y) with +X to the right: +Z points down the page, so a
// walker's left (-Z when walking along +X) is on its left as seen, and positive yaws turn
// counter-clockwise, as in Blender's top view of scene.glb. Marks carry classes a script or test
// can count: "fl"/"fr" a left/right footprint (one per footstep), "walked" the path of an actor
// past the footprint budget, "route" an actor's planned route, "decision" a decision label,
// "ob step"/"ob around"/"ob planned"/"ob other" an obstacle. Footprints are to scale, but at
// least 12 px long (up to twice their size); obstacles under 6 px get a ring. The map shows where
// the actors went and the obstacles met on the way, with 5 m around for the planned ones (which
// are cut at its edge).
//
// For the first options.detailed_actors actors:
// - Side views: one <svg class="sideview"> per crossing of the record (ActorRecord::crossings),
//   then one per measured crossing (eval::CrossingFigures) the record does not have, each to scale:
//   "sv-obstacle" the obstacle as the lead swing's line cuts its footprint, "lead-path" and
//   "trail-path" the sole's height above the ground along each swing (gait::SoleHeightAt) against
//   distance along the walk, from lift-off to landing, "sv-other" any other obstacle under the
//   swings; a table beside it gives the planned and measured fractions and clearances.
// - Time lines: one <svg class="timeline"> per actor: a "tau" path per obstacle met (decided about
//   or crossed) with its τ = distance to its near edge along the root's heading / root speed, from
//   when it is within view_range_m ahead until it is reached; a "footfall fl"/"footfall fr" tick
//   per footstep at its landing; a "decision-mark" per decision (its action and perceived τ).
std::string ReportToHtml(const world::World& world, const record::RunRecord& run,
                         const eval::RunMetrics& metrics,
                         const eval::SteerBenchScores* steerbench = nullptr,
                         const std::vector<eval::RealismTable>& realism = {},
                         const ReportOptions& options = {});

}  // namespace tauwalk::report
