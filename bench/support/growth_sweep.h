// `tauwalk bench --growth`'s sweeps of scene::CrowdGridScene: which scenes are run, in which
// panel and line of the plot each lands, and the quantity it is drawn at; and the bench's default
// scenes (docs/benchmarks.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "bench/support/growth_plot.h"
#include "tauwalk/scene/builtin_scenes.h"
#include "tauwalk/scene/scene_desc.h"

namespace tauwalk::bench {

// The default crowd grid's square, which the growth sweep's reference crowd stands on. [m]
inline constexpr double kDefaultSideM = scene::CrowdGridSpec{}.size_m;
// The growth plot's line colours (chart::LineColour), one per system.
inline constexpr int kTauwalkColour = 0;
inline constexpr int kDetourColour = 1;

// The grids of docs/benchmarks.md.
std::vector<std::string> DefaultBenchScenes();

// The three sweeps of the growth plot.
struct SweepOptions {
  // The reference crowd: this many actors on the default 200 m square. The obstacle and density
  // sweeps have this many actors; the actors sweep keeps its density. [> 0]
  int crowd = 10000;
  // Actors, on squares scaled to keep the reference crowd's density; one line per entry of
  // `actor_boxes`, boxes per 200 m square, scaled with the square.
  std::vector<int> actors = {1000, 2000, 5000, 10000, 20000, 50000, 100000};
  std::vector<int> actor_boxes = {0, 1000};
  // The reference crowd among them (not more: boxes keep starts 1.7 m off, and 3000 boxes on the
  // 200 m square leave room for 9,102 of 10,000 actors; 10,000 boxes, of which 5,274 fit, for 2,016).
  std::vector<int> boxes = {0, 100, 300, 1000, 2000};
  std::vector<double> sides = {400, 283, 200, 141, 100};  // The reference crowd on them. [m]
};

// The growth sweep's three panels and the scene names of each of their points, in the order
// they are run.
struct SweepPoint {
  std::size_t panel = 0;
  std::size_t line = 0;  // Of the panel's scene families (before the systems are crossed in).
  std::string name;
};

struct Sweep {
  std::vector<GrowthPanel> panels;    // One series per family and system, points still empty.
  std::vector<std::size_t> families;  // Per panel.
  std::vector<SweepPoint> points;
};

// The sweeps' panels (a series per family and system; DetourCrowd's only when `detour`) and their
// scenes' names, in the order they are run.
Sweep MakeSweep(const SweepOptions& options, bool detour);

// Panel `panel`'s quantity of a scene, as it was made (a crowded square holds fewer than asked
// for): actors, boxes, or actors per m².
double PanelX(std::size_t panel, const scene::SceneDesc& s);

}  // namespace tauwalk::bench
