// A crowd measured as pedestrian experiments are (Zhang et al. 2011; Steffen & Seyfried 2010;
// pedestrian-flow-data.md §3): the flow through lines and the density and speed in areas, classic
// and Voronoi, from the trajectories sampled at a fixed rate (eval/trajectories.h), in the steady
// state only. docs/crowd-validation.md says how each figure is taken.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "tauwalk/core/vec.h"
#include "tauwalk/record/locomotion_record.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::eval {

struct CrowdMeasureConfig {
  double rate_hz = 10.0;  // Trajectory samples per second. [Hz] (0, 1000]
  // The steady state kept: the middle share of a line's crossings (by count) and of the time an
  // area holds anyone, the build-up and the emptying cut off equally either side. [(0, 1]]
  double steady_share = 0.8;
  // Voronoi cells are cut by a polygon of this radius around each person (JPSreport's and PedPy's
  // cut-off), so that a person at the edge of a crowd does not own the empty floor. [m] [> 0]
  double cutoff_radius_m = 1.0;
  int cutoff_edges = 12;  // Of that polygon. [>= 3]
  // Lanes are counted in bands this wide across an area (along z), about a body's width. [m] [> 0]
  double lane_band_m = 0.5;
};

// Flow through a measurement line: each person counted once, at its first crossing in the line's
// direction (scene::MeasurementLine), the time interpolated between samples.
struct LineFlow {
  std::string id;
  double length_m = 0.0;
  int crossings = 0;            // People who crossed in the counted direction.
  int crossings_back = 0;       // People who crossed the other way (first crossing each).
  std::vector<double> times_s;  // Of the counted crossings, in order. [s]
  // (N - 1) / (t_last - t_first) over every crossing; NaN below two. [1/s]
  double flow_per_s = 0.0;
  // The same over the steady crossings: the middle steady_share of them, from steady_from_s to
  // steady_to_s; NaN below two. [1/s], [s]
  double steady_flow_per_s = 0.0;
  double steady_from_s = 0.0, steady_to_s = 0.0;
  double steady_specific_flow = 0.0;  // steady_flow_per_s / length_m. [1/(m·s)]
};

// Density and speed in an area at one instant, or their means over the steady frames.
struct AreaFigures {
  double density_per_m2 = 0.0;  // [1/m²]
  double speed_mps = 0.0;       // NaN when nobody was there. [m/s]
  double specific_flow = 0.0;   // density · speed, per frame. [1/(m·s)]
};

struct AreaMeasure {
  std::string id;
  double area_m2 = 0.0;
  // The steady frames: the middle steady_share of the span from the first to the last frame that
  // holds anyone (classic count >= 1). NaN when it never holds anyone. [s]
  double steady_from_s = 0.0, steady_to_s = 0.0;
  int frames = 0;  // Steady frames averaged over.
  // Classic: N inside / A, the mean speed of those inside; the per-frame figures averaged over the
  // steady frames (speed over those that hold anyone).
  AreaFigures classic;
  // Voronoi: (1/A) Σ |cell_i ∩ A| / |cell_i|, and the speed field Σ |cell_i ∩ A| v_i over the part
  // of A the cells cover; averaged likewise.
  AreaFigures voronoi;
  // How far those inside walk in lanes: Rex & Löwen's order parameter (LaneOrder), and what people
  // mixed at random would give, averaged over the steady frames that hold anyone; NaN when none do.
  // [0, 1]
  double lane_order = 0.0;
  double lane_order_mixed = 0.0;
};

struct CrowdMeasures {
  std::vector<LineFlow> lines;  // In the scene's order.
  std::vector<AreaMeasure> areas;
  double rate_hz = 0.0, steady_share = 0.0;  // As measured (CrowdMeasureConfig).
};

// Measures `run` (scene order of actors) at what `measurements` names. Never fails: a line nobody
// crosses has no crossings, an area nobody enters has NaN times and zero density.
CrowdMeasures MeasureCrowd(const record::RunRecord& run, const scene::Measurements& measurements,
                           const CrowdMeasureConfig& config = {});

// The parts, for tests and for other experiments:

// (n - 1) / (times[last] - times[first]) of sorted crossing times, over [first, last]; NaN when
// fewer than two. [1/s]
double FlowBetween(std::span<const double> times, std::size_t first, std::size_t last);
// N / Δt: the crossings within [from_s, to_s) over its length. [1/s]
double FlowInWindow(std::span<const double> times, double from_s, double to_s);

// One instant: the classic and Voronoi figures of `area` for people at `positions` moving at
// `velocities` (all of them, inside or not: those outside own cells that reach in).
AreaFigures ClassicFigures(const scene::MeasurementArea& area, std::span<const Vec2> positions,
                           std::span<const Vec2> velocities);
// Rex & Löwen's (2007) lane order parameter of one instant: the area cut into bands `band_m` wide
// across z, Φ = the mean over the bands that hold anyone of ((n₊ − n₋) / (n₊ + n₋))², n₊ and n₋
// those inside going +x and −x (`heads_plus_x`: by where each is going, not how it happens to
// move). 1 for clean lanes. `mixed` is what the same people in the same bands would give, their
// ways drawn at random (each band's 1 / n, averaged likewise). Both NaN when nobody is inside.
struct LaneOrderFigures {
  double order = 0.0;
  double mixed = 0.0;
};
LaneOrderFigures LaneOrder(const scene::MeasurementArea& area, std::span<const Vec2> positions,
                           std::span<const char> heads_plus_x, double band_m);
AreaFigures VoronoiFigures(const scene::MeasurementArea& area, std::span<const Vec2> positions,
                           std::span<const Vec2> velocities, const CrowdMeasureConfig& config = {});

}  // namespace tauwalk::eval
