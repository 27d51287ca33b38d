// `tauwalk experiments`: the crowd experiments of pedestrian research (scene/experiment_scenes.h)
// run and measured as the laboratories measure people (eval/crowd_measures.h), each figure printed
// beside the human one (eval/crowd_reference.h) with pass or fail, and the plots of J(b) and of the
// fundamental diagram over the published data.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "experiment_plot.h"
#include "tauwalk/eval/crowd_measures.h"
#include "tauwalk/eval/crowd_reference.h"
#include "tauwalk/eval/trajectories.h"
#include "tauwalk/pipeline/run.h"
#include "tauwalk/scene/experiment_scenes.h"
#include "tauwalk/sim/simulation.h"
#include "tauwalk/world/world.h"

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;
namespace ref = eval::crowd_reference;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kWidths[] = {0.8, 1.0, 1.2, 1.4, 1.6, 2.0, 2.5};  // [m]
constexpr double kOneWayDensities[] = {0.5, 1.0, 2.0, 3.0, 4.0};   // [1/m²]
constexpr double kTwoWayDensities[] = {0.5, 1.0, 2.0};             // [1/m²]

// A scene of an experiment and what its run gave.
struct SceneRun {
  std::string name;
  scene::SceneDesc scene;
  double max_time_s = 0.0;
  // Measured:
  eval::CrowdMeasures crowd;
  int actors = 0, arrived = 0;
  int samples_in_walls = 0;  // Trajectory samples with the pelvis inside an obstacle.
  int walkers_in_walls = 0;  // Actors with any such sample.
  double end_s = 0.0;        // When the last actor stopped. [s]
  double wall_s = 0.0;       // Wall-clock time of the run. [s]
};

// A row of the table.
struct Row {
  std::string experiment, figure, measured, reference, verdict;
};

struct Experiment {
  std::string name;  // What --only picks: "bottleneck", "rimea-9", ...
  std::vector<SceneRun> runs;
  // The rows, from the runs once they are done.
  std::vector<Row> (*judge)(const Experiment&) = nullptr;
};

std::string F(double x, int decimals = 2) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : "-";
}
std::string Verdict(bool pass) { return pass ? "pass" : "FAIL"; }

const eval::LineFlow* FindLine(const SceneRun& run, std::string_view id) {
  for (const eval::LineFlow& l : run.crowd.lines) {
    if (l.id == id) return &l;
  }
  return nullptr;
}
const eval::AreaMeasure* FindArea(const SceneRun& run, std::string_view id) {
  for (const eval::AreaMeasure& a : run.crowd.areas) {
    if (a.id == id) return &a;
  }
  return nullptr;
}
double SteadyFlow(const SceneRun& run, std::string_view line) {
  const eval::LineFlow* l = FindLine(run, line);
  return l != nullptr ? l->steady_flow_per_s : kNaN;
}
// The last crossing of any line: when the last person got out. [s]
double LastCrossing(const SceneRun& run) {
  double last = kNaN;
  for (const eval::LineFlow& l : run.crowd.lines) {
    if (!l.times_s.empty())
      last = std::isfinite(last) ? std::max(last, l.times_s.back()) : l.times_s.back();
  }
  return last;
}
// People out: across every line, or across `exit` only (where one line follows another).
int Crossings(const SceneRun& run, std::string_view exit = {}) {
  int n = 0;
  for (const eval::LineFlow& l : run.crowd.lines)
    n += exit.empty() || l.id == exit ? l.crossings : 0;
  return n;
}
std::string Out(const SceneRun& run, std::string_view exit = {}) {
  return fmt::format("{}/{} out", Crossings(run, exit), run.actors);
}
bool AllOut(const SceneRun& run) { return Crossings(run) == run.actors; }

// The door width a bottleneck scene was made for, from its line.
double DoorWidth(const SceneRun& run) {
  const eval::LineFlow* l = FindLine(run, "door");
  return l != nullptr ? l->length_m : kNaN;
}

std::vector<Row> JudgeBottleneck(const Experiment& e) {
  std::vector<Row> rows;
  double error_sum = 0.0, previous = -1.0;
  int compared = 0;
  bool grows = true, all_out = true;
  std::optional<double> at14;
  for (const SceneRun& run : e.runs) {
    const double b = DoorWidth(run), j = SteadyFlow(run, "door");
    const double human = ref::ReferenceBottleneckFlow(b);
    if (std::isfinite(human)) {
      error_sum += std::abs((std::isfinite(j) ? j : 0.0) - human);
      ++compared;
    }
    grows &= std::isfinite(j) && j > previous;
    previous = std::isfinite(j) ? j : previous;
    all_out &= AllOut(run);
    if (std::abs(b - 1.4) < 1e-9) at14 = j;
    rows.push_back({run.name, fmt::format("J at b = {} m [1/s]", F(b, 1)),
                    fmt::format("{} ({})", F(j), Out(run)), F(human) + " (mean of the lab data)",
                    std::isfinite(j) && std::abs(j - human) <= ref::kBottleneckMaxMeanError
                        ? "pass"
                        : "FAIL"});
  }
  if (at14) {
    rows.push_back({"bottleneck", "J at 1.4 m >= floor [1/s]", F(*at14),
                    fmt::format(">= {} (aim {}-{})", F(ref::kBottleneck14Floor),
                                F(ref::kBottleneck14AimLo, 1), F(ref::kBottleneck14AimHi, 1)),
                    Verdict(std::isfinite(*at14) && *at14 >= ref::kBottleneck14Floor)});
  }
  if (compared > 1) {
    const double mae = error_sum / compared;
    rows.push_back({"bottleneck", "mean abs(J - data) over the sweep [1/s]", F(mae),
                    fmt::format("<= {}", F(ref::kBottleneckMaxMeanError, 1)),
                    Verdict(mae <= ref::kBottleneckMaxMeanError)});
    rows.push_back({"bottleneck", "J grows with b", grows ? "yes" : "no", "yes", Verdict(grows)});
  }
  rows.push_back(
      {"bottleneck", "everyone leaves the room", all_out ? "yes" : "no", "yes", Verdict(all_out)});
  return rows;
}

// The set density a corridor was made at: its name's number.
double SetDensity(const SceneRun& run) {
  return std::stod(run.name.substr(run.name.rfind('-') + 1));
}

std::vector<Row> JudgeOneWay(const Experiment& e) {
  std::vector<Row> rows;
  double peak = kNaN, previous_speed = 1e9;
  bool falls = true;
  for (const SceneRun& run : e.runs) {
    const double set = SetDensity(run);
    const eval::AreaMeasure* a = FindArea(run, "middle");
    if (a == nullptr) continue;
    const double v = a->voronoi.speed_mps, rho = a->voronoi.density_per_m2;
    const double js = a->voronoi.specific_flow;
    peak = std::isfinite(peak) ? std::max(peak, js) : js;
    falls &= std::isfinite(v) && v < previous_speed;
    previous_speed = std::isfinite(v) ? v : previous_speed;
    std::string reference = fmt::format("Weidmann {}", F(ref::WeidmannSpeed(set)));
    std::string verdict = "-";
    for (const ref::SpeedBand& band : ref::kOneWaySpeedBands) {
      if (std::abs(band.density_per_m2 - set) > 1e-9) continue;
      reference =
          fmt::format("{}-{} (±{})", F(band.lo), F(band.hi), F(ref::kCorridorSpeedTolerance));
      verdict = Verdict(std::isfinite(v) && v >= band.lo - ref::kCorridorSpeedTolerance &&
                        v <= band.hi + ref::kCorridorSpeedTolerance);
    }
    rows.push_back({run.name, fmt::format("speed at {} /m² [m/s]", F(set, 1)),
                    fmt::format("{} (ρV {}, classic {} /m², {})", F(v), F(rho),
                                F(a->classic.density_per_m2), Out(run)),
                    reference, verdict});
    rows.push_back({run.name, fmt::format("specific flow at {} /m² [1/(m·s)]", F(set, 1)), F(js),
                    fmt::format("Weidmann {}", F(set * ref::WeidmannSpeed(set))), "-"});
  }
  if (e.runs.size() > 1) {
    rows.push_back(
        {"corridor-1way", "speed falls with density", falls ? "yes" : "no", "yes", Verdict(falls)});
    rows.push_back({"corridor-1way", "peak specific flow [1/(m·s)]", F(peak),
                    fmt::format("{}-{}", F(ref::kOneWayPeakSpecificFlowLo, 1),
                                F(ref::kOneWayPeakSpecificFlowHi, 1)),
                    Verdict(peak >= ref::kOneWayPeakSpecificFlowLo &&
                            peak <= ref::kOneWayPeakSpecificFlowHi)});
  }
  return rows;
}

std::vector<Row> JudgeTwoWay(const Experiment& e) {
  std::vector<Row> rows;
  for (const SceneRun& run : e.runs) {
    const double set = SetDensity(run);
    const eval::AreaMeasure* a = FindArea(run, "middle");
    if (a == nullptr) continue;
    const double js = a->voronoi.specific_flow;
    double zhang = kNaN;
    for (const ref::SpeedAtDensity& p : ref::kZhang2012TwoWay) {
      if (std::abs(p.density_per_m2 - set) < 1e-9) zhang = p.speed_mps;
    }
    rows.push_back(
        {run.name, fmt::format("speed at {} /m² [m/s]", F(set, 1)),
         fmt::format("{} (ρV {})", F(a->voronoi.speed_mps), F(a->voronoi.density_per_m2)),
         fmt::format("Zhang 2012 {}", F(zhang)), "-"});
    rows.push_back(
        {run.name, fmt::format("specific flow at {} /m² [1/(m·s)]", F(set, 1)), F(js),
         fmt::format("{}-{}", F(ref::kTwoWaySpecificFlowLo, 1), F(ref::kTwoWaySpecificFlowHi, 1)),
         Verdict(js >= ref::kTwoWaySpecificFlowLo && js <= ref::kTwoWaySpecificFlowHi)});
    // Lanes form when the order is at least halfway from people mixed at random to clean lanes.
    const double lanes_at = 0.5 * (a->lane_order_mixed + 1.0);
    rows.push_back(
        {run.name, "lane order Φ in the middle (Rex & Löwen)",
         fmt::format("{} (mixed at random {})", F(a->lane_order), F(a->lane_order_mixed)),
         fmt::format(">= {} (halfway to 1)", F(lanes_at)),
         Verdict(std::isfinite(a->lane_order) && a->lane_order >= lanes_at)});
    rows.push_back({run.name, "nobody stuck (everyone arrives)",
                    fmt::format("{}/{}", run.arrived, run.actors), "all",
                    Verdict(run.arrived == run.actors)});
  }
  return rows;
}

std::vector<Row> JudgeRimea1(const Experiment& e) {
  const SceneRun& run = e.runs.front();
  const eval::LineFlow* end = FindLine(run, "end");
  const double t = end != nullptr && !end->times_s.empty() ? end->times_s.front() : kNaN;
  return {{"rimea-1", "time to walk 40 m [s]", F(t, 1),
           fmt::format("{}-{}", F(ref::kRimea1TimeLo, 0), F(ref::kRimea1TimeHi, 0)),
           Verdict(t >= ref::kRimea1TimeLo && t <= ref::kRimea1TimeHi)}};
}

std::vector<Row> JudgeRimea6(const Experiment& e) {
  const SceneRun& run = e.runs.front();
  return {{"rimea-6", "round the corner", Out(run), "all", Verdict(AllOut(run))}};
}

// Nobody walks through a wall, in any experiment: the trajectory samples (10 a second) with a
// pelvis inside an obstacle, over all of the experiment's scenes, and who.
Row InWallsRow(const Experiment& e) {
  int samples = 0;
  std::string where;
  for (const SceneRun& run : e.runs) {
    samples += run.samples_in_walls;
    if (run.samples_in_walls > 0) {
      where += fmt::format("{}{}: {}", where.empty() ? " (" : ", ", run.name, run.walkers_in_walls);
    }
  }
  if (!where.empty()) where += " walkers)";
  return {e.name, "samples with a pelvis inside a wall", std::to_string(samples) + where, "0",
          Verdict(samples == 0)};
}

// Per scene, when its last person was out, and whether everyone was.
std::vector<Row> EvacuationRows(const Experiment& e) {
  std::vector<Row> rows;
  for (const SceneRun& run : e.runs) {
    rows.push_back({run.name, "time until the last is out [s]",
                    fmt::format("{} ({})", F(LastCrossing(run), 1), Out(run)), "-",
                    Verdict(AllOut(run))});
  }
  return rows;
}

std::vector<Row> JudgeRimea9(const Experiment& e) {
  std::vector<Row> rows = EvacuationRows(e);
  if (e.runs.size() == 2) {
    const double ratio = LastCrossing(e.runs[1]) / LastCrossing(e.runs[0]);
    rows.push_back({"rimea-9", "time ratio, two exits / four", F(ratio),
                    fmt::format("{}-{}", F(ref::kRimea9RatioLo, 1), F(ref::kRimea9RatioHi, 1)),
                    Verdict(ratio >= ref::kRimea9RatioLo && ratio <= ref::kRimea9RatioHi &&
                            AllOut(e.runs[0]) && AllOut(e.runs[1]))});
  }
  return rows;
}

std::vector<Row> JudgeRimea12(const Experiment& e) {
  const SceneRun& run = e.runs.front();
  const double j1 = SteadyFlow(run, "door_1"), j2 = SteadyFlow(run, "door_2");
  const eval::AreaMeasure* a1 = FindArea(run, "front_1");
  const eval::AreaMeasure* a2 = FindArea(run, "front_2");
  const double rho1 = a1 != nullptr ? a1->classic.density_per_m2 : kNaN;
  const double rho2 = a2 != nullptr ? a2->classic.density_per_m2 : kNaN;
  // Two flows measured on a few dozen crossings each: "not above" within 5 %.
  return {{"rimea-12", "flow at door 2 / door 1 [1/s]", fmt::format("{} / {}", F(j2), F(j1)),
           "door 2 <= door 1", Verdict(j2 <= 1.05 * j1)},
          {"rimea-12", "density before door 2 / door 1 [1/m²]",
           fmt::format("{} / {} ({})", F(rho2), F(rho1), Out(run, "door_2")),
           fmt::format("door 2 < {}, below door 1", F(ref::kRimea12MostDensityBeforeSecond, 1)),
           Verdict(rho2 < ref::kRimea12MostDensityBeforeSecond && rho2 < rho1)}};
}

std::vector<Row> JudgeRimea15(const Experiment& e) {
  std::vector<Row> rows = EvacuationRows(e);
  if (e.runs.size() == 3) {
    const double corner = LastCrossing(e.runs[0]), low = LastCrossing(e.runs[1]),
                 high = LastCrossing(e.runs[2]);
    rows.push_back({"rimea-15", "corner between short and long [s]",
                    fmt::format("{} in [{}, {}]", F(corner, 1), F(low, 1), F(high, 1)),
                    "short <= corner <= long", Verdict(corner >= low && corner <= high)});
  }
  return rows;
}

SceneRun Named(scene::SceneDesc scene, double max_time_s) {
  SceneRun run;
  run.name = scene.name;
  run.scene = std::move(scene);
  run.max_time_s = max_time_s;
  return run;
}

// The experiments, full size or quick (a few dozen people, short corridors: seconds, for tests).
std::vector<Experiment> MakeExperiments(bool quick) {
  std::vector<Experiment> all;
  Experiment bottleneck{"bottleneck", {}, JudgeBottleneck};
  for (const double b : kWidths) {
    scene::BottleneckSpec spec;
    spec.width_m = b;
    if (quick) {
      spec.people = 30;
      spec.depth_m = 3.0;
    }
    bottleneck.runs.push_back(Named(scene::BottleneckScene(spec), quick ? 60.0 : 300.0));
  }
  all.push_back(std::move(bottleneck));
  for (const bool two_way : {false, true}) {
    Experiment corridor{
        two_way ? "corridor-2way" : "corridor-1way", {}, two_way ? JudgeTwoWay : JudgeOneWay};
    for (const double rho :
         two_way ? std::vector<double>(std::begin(kTwoWayDensities), std::end(kTwoWayDensities))
                 : std::vector<double>(std::begin(kOneWayDensities), std::end(kOneWayDensities))) {
      scene::CorridorSpec spec;
      spec.density = rho;
      spec.two_way = two_way;
      spec.length_m = quick ? 12.0 : 40.0;
      spec.fill_m = quick ? 4.0 : two_way ? 15.0 : 20.0;
      corridor.runs.push_back(Named(scene::CorridorScene(spec), quick ? 30.0 : 150.0));
    }
    all.push_back(std::move(corridor));
  }
  const auto rimea = [quick](int test, scene::RimeaVariant variant, int quick_people,
                             double max_time_s) {
    scene::RimeaSpec spec;
    spec.test = test;
    spec.variant = variant;
    if (quick) spec.people = quick_people;
    return Named(*scene::RimeaScene(spec), quick ? std::min(max_time_s, 90.0) : max_time_s);
  };
  using V = scene::RimeaVariant;
  all.push_back({"rimea-1", {rimea(1, V::kDefault, 1, 60.0)}, JudgeRimea1});
  all.push_back({"rimea-6", {rimea(6, V::kDefault, 20, 120.0)}, JudgeRimea6});
  all.push_back({"rimea-9",
                 {rimea(9, V::kDefault, 60, 900.0), rimea(9, V::kTwoExits, 60, 900.0)},
                 JudgeRimea9});
  all.push_back({"rimea-12", {rimea(12, V::kDefault, 30, 300.0)}, JudgeRimea12});
  all.push_back({"rimea-15",
                 {rimea(15, V::kDefault, 40, 300.0), rimea(15, V::kShort, 40, 300.0),
                  rimea(15, V::kLong, 40, 300.0)},
                 JudgeRimea15});
  return all;
}

// Keeps the experiments (or single scenes of them) that --only names; false when a name matches
// nothing.
bool Select(const std::vector<std::string>& only, std::vector<Experiment>* all) {
  if (only.empty()) return true;
  std::vector<Experiment> kept;
  for (const std::string& name : only) {
    bool found = false;
    for (Experiment& e : *all) {
      if (e.name == name) {
        kept.push_back(e);
        found = true;
        continue;
      }
      for (const SceneRun& run : e.runs) {
        if (run.name != name || e.runs.size() == 1) continue;
        kept.push_back({e.name, {run}, e.judge});
        found = true;
      }
    }
    if (!found) {
      PrintError(
          fmt::format("--only {}: no such experiment (try: bottleneck, corridor-1way, "
                      "corridor-2way, rimea-1, rimea-6, rimea-9, rimea-12, rimea-15, or "
                      "one scene of them: {})",
                      name, scene::kExperimentGrammar));
      return false;
    }
  }
  *all = std::move(kept);
  return true;
}

// The trajectory samples with the pelvis inside an obstacle, and the actors they come from.
void CountInWalls(const world::World& world, const record::RunRecord& record, SceneRun& run) {
  std::vector<char> inside(record.actors.size(), 0);
  run.samples_in_walls = 0;
  eval::ForEachTrajectorySample(record, eval::kTrajectoryRateHz,
                                [&](const eval::TrajectorySample& s) {
                                  for (const world::Obstacle& o : world.obstacles()) {
                                    if (world::Contains(o, s.position)) {
                                      ++run.samples_in_walls;
                                      inside[s.actor] = 1;
                                      break;
                                    }
                                  }
                                });
  run.walkers_in_walls = static_cast<int>(std::count(inside.begin(), inside.end(), 1));
}

// Runs one scene: with an output folder, `tauwalk run`'s whole pipeline (no animation); else the
// simulation and the measures alone.
Status RunScene(const ExperimentsOptions& options, SceneRun& run) {
  const auto started = std::chrono::steady_clock::now();
  sim::SimConfig config;
  config.max_time_s = run.max_time_s;
  config.threads = options.threads;
  const world::World world(run.scene);
  record::RunRecord record;
  if (!options.output_dir.empty()) {
    pipeline::RunOptions run_options;
    run_options.config = config;
    run_options.posed.assign(run.scene.actors.size(), false);
    run_options.output_dir = (fs::path(options.output_dir) / run.name).string();
    Result<pipeline::RunResult> result = pipeline::Run(run.scene, world, run_options);
    if (!result.ok()) return result.errors();
    run.crowd = std::move(*result->crowd);
    record = std::move(result->record);
  } else {
    Result<record::RunRecord> simulated = sim::Simulate(run.scene, world, config);
    if (!simulated.ok()) return simulated.errors();
    record = std::move(simulated).value();
    run.crowd = eval::MeasureCrowd(record, run.scene.measurements);
  }
  run.actors = static_cast<int>(record.actors.size());
  for (const record::ActorRecord& a : record.actors) {
    run.arrived += a.reached_goal ? 1 : 0;
    run.end_s = std::max(run.end_s, a.time_s);
  }
  CountInWalls(world, record, run);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return {};
}

void PrintTable(const std::vector<Row>& rows, bool markdown) {
  const std::vector<std::string> header = {"experiment", "figure", "tauwalk", "people", "verdict"};
  std::vector<std::vector<std::string>> cells = {header};
  for (const Row& r : rows)
    cells.push_back({r.experiment, r.figure, r.measured, r.reference, r.verdict});
  if (markdown) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string line = "|";
      for (const std::string& c : cells[i]) line += " " + c + " |";
      fmt::print("{}\n", line);
      if (i == 0) fmt::print("|---|---|---|---|---|\n");
    }
    return;
  }
  // Widths in code points (², ρ and · are one column each).
  const auto width = [](const std::string& s) {
    return static_cast<std::size_t>(std::count_if(
        s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
  };
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& line : cells) {
    for (std::size_t c = 0; c < line.size(); ++c) widths[c] = std::max(widths[c], width(line[c]));
  }
  for (const auto& line : cells) {
    std::string text;
    for (std::size_t c = 0; c < line.size(); ++c) {
      text += line[c];
      if (c + 1 < line.size()) text += std::string(widths[c] - width(line[c]) + 2, ' ');
    }
    fmt::print("{}\n", text);
  }
}

// J against b over the laboratory data; speed and specific flow against density over Weidmann's
// curve and Zhang's points.
std::vector<std::pair<std::string, std::string>> Plots(const std::vector<Experiment>& experiments,
                                                       const std::string& conditions) {
  std::vector<std::pair<std::string, std::string>> plots;
  PlotSeries lab{"laboratory data (pedestrian-flow-data.md §1)", 1, false, true, true, {}};
  for (const ref::BottleneckFlow& r : ref::kBottleneckFlows) {
    if (r.width_m > 2.8) continue;
    lab.data.push_back(
        {r.width_m, 0.5 * (r.flow_lo + r.flow_hi),
         fmt::format("{}, {} m: {}", r.source, r.width_m, F(0.5 * (r.flow_lo + r.flow_hi)))});
  }
  PlotSeries ours{"tauwalk", 0, true, true, false, {}};
  PlotSeries v_ours{"tauwalk, one-way", 0, true, true, false, {}};
  PlotSeries v_two{"tauwalk, two-way", 2, true, true, false, {}};
  PlotSeries js_ours = v_ours, js_two = v_two;
  for (const Experiment& e : experiments) {
    for (const SceneRun& run : e.runs) {
      if (e.name == "bottleneck") {
        ours.data.push_back({DoorWidth(run), SteadyFlow(run, "door"), run.name});
      }
      const eval::AreaMeasure* a = FindArea(run, "middle");
      if (a == nullptr || (e.name != "corridor-1way" && e.name != "corridor-2way")) continue;
      const bool two = e.name == "corridor-2way";
      (two ? v_two : v_ours)
          .data.push_back({a->voronoi.density_per_m2, a->voronoi.speed_mps, run.name});
      (two ? js_two : js_ours)
          .data.push_back({a->voronoi.density_per_m2, a->voronoi.specific_flow, run.name});
    }
  }
  if (!ours.data.empty()) {
    plots.emplace_back(
        "bottleneck-flow.svg",
        ExperimentPlotSvg("tauwalk experiments: flow through a bottleneck",
                          {"Steady flow J through a door of width b: 180 people or "
                           "115 per metre, room 8 m wide (" +
                               conditions + ").",
                           "Open dots: the laboratory experiments (Seyfried 2009, "
                           "Liddle 2011, Kretz 2006, Nagai 2006, Müller 1981, Daamen 2010)."},
                          {{"J(b)", "door width b [m]", "J [1/s]", {lab, ours}}}));
  }
  if (!v_ours.data.empty() || !v_two.data.empty()) {
    PlotSeries weidmann{"Weidmann 1993", 3, true, false, false, {}};
    PlotSeries weidmann_js = weidmann;
    for (int k = 1; k <= 50; ++k) {
      const double rho = 0.1 * k;
      weidmann.data.push_back({rho, ref::WeidmannSpeed(rho), ""});
      weidmann_js.data.push_back({rho, rho * ref::WeidmannSpeed(rho), ""});
    }
    PlotSeries zhang{"Zhang 2011, one-way", 1, false, true, true, {}};
    PlotSeries zhang2{"Zhang 2012, two-way", 4, false, true, true, {}};
    PlotSeries zhang_js = zhang, zhang2_js = zhang2;
    for (const ref::SpeedAtDensity& p : ref::kZhang2011OneWay) {
      zhang.data.push_back(
          {p.density_per_m2, p.speed_mps, fmt::format("{} /m²", p.density_per_m2)});
      zhang_js.data.push_back({p.density_per_m2, p.density_per_m2 * p.speed_mps, ""});
    }
    for (const ref::SpeedAtDensity& p : ref::kZhang2012TwoWay) {
      zhang2.data.push_back(
          {p.density_per_m2, p.speed_mps, fmt::format("{} /m²", p.density_per_m2)});
      zhang2_js.data.push_back({p.density_per_m2, p.density_per_m2 * p.speed_mps, ""});
    }
    plots.emplace_back(
        "fundamental-diagram.svg",
        ExperimentPlotSvg(
            "tauwalk experiments: the fundamental diagram",
            {"Voronoi density and speed in a 2 m x 2 m area of a 4 m corridor, steady "
             "frames (" +
             conditions + ")."},
            {{"Speed", "density [1/m²]", "speed [m/s]", {weidmann, zhang, zhang2, v_ours, v_two}},
             {"Specific flow",
              "density [1/m²]",
              "specific flow [1/(m·s)]",
              {weidmann_js, zhang_js, zhang2_js, js_ours, js_two}}}));
  }
  return plots;
}

}  // namespace

int ExperimentsCommand(const ExperimentsOptions& options) {
  std::vector<Experiment> experiments = MakeExperiments(options.quick);
  if (!Select(options.only, &experiments)) return kExitBadInput;
  const std::string conditions =
      fmt::format("{}, dt 1/60 s, {} thread{}", options.quick ? "quick" : "full size",
                  options.threads, options.threads == 1 ? "" : "s");
  fmt::print("tauwalk experiments: {}\n", conditions);
  std::fflush(stdout);
  std::vector<Row> rows;
  const auto started = std::chrono::steady_clock::now();
  for (Experiment& e : experiments) {
    for (SceneRun& run : e.runs) {
      if (Status status = RunScene(options, run); !status.ok()) {
        PrintErrors(status.errors());
        return kExitFailure;
      }
    }
    for (Row& r : e.judge(e)) rows.push_back(std::move(r));
    rows.push_back(InWallsRow(e));
  }
  fmt::print("\n");
  PrintTable(rows, options.markdown);
  const int failed = static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.verdict == "FAIL"; }));
  const int passed = static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.verdict == "pass"; }));
  fmt::print("\n{} passed, {} failed\n", passed, failed);
  for (const Experiment& e : experiments) {
    for (const SceneRun& run : e.runs) {
      fmt::print("{}{}: {} people, {} arrived, simulated {:.1f} s in {:.1f} s\n",
                 options.markdown ? "- " : "", run.name, run.actors, run.arrived, run.end_s,
                 run.wall_s);
    }
  }
  fmt::print("{}total: {:.1f} s\n", options.markdown ? "- " : "",
             std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (!options.output_dir.empty()) {
    for (const auto& [name, svg] : Plots(experiments, conditions)) {
      const fs::path path = fs::path(options.output_dir) / name;
      std::ofstream file(path, std::ios::binary | std::ios::trunc);
      file << svg;
      if (!file.good()) {
        PrintError(fmt::format("cannot write {}", path.string()));
        return kExitFailure;
      }
      fmt::print("wrote {}\n", path.string());
    }
  }
  return kExitOk;
}

}  // namespace tauwalk::cli
