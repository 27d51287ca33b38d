// `tauwalk realism DIR`: the figures of a run's metrics.json next to what people measurably do
// (shared/reference/human-locomotion-data.md; the row each reference comes from is named), and
// whether each falls within the human range. Also the one-line-per-actor digest `tauwalk run`
// prints. Everything is read back from the JSON files the run wrote, so the table and the digest
// always show what is on disk.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "file_bytes.h"

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kMetricsFormat = "tauwalk.metrics/1";
// Values this close to a range's end count as on it (the files round to 1e-6).
constexpr double kRangeSlack = 1e-9;
// How many figures outside their range `tauwalk run`'s summary names per actor.
constexpr std::size_t kSummaryNamedFigures = 3;

// One figure and the human range it is judged against.
struct Check {
  const char* figure;
  const char* unit;  // Printed after the value ("m/s", "%", "°"), may be empty.
  int decimals;      // Of the printed value.
  double scale;      // Value as printed = value as stored x scale (0.61 -> 61 %).
  double lo;         // The human range, in printed units.
  double hi;
  bool hi_open;           // The range excludes hi ("< 1 mm").
  const char* reference;  // The range as people read it.
  const char* source;     // The row of human-locomotion-data.md (or where else it is from).
};

struct Row {
  std::string figure;
  std::string measured;  // "-" when the run has nothing to measure
  std::string reference;
  std::string status;  // "within", "outside" or "n/a"
  std::string source;
};

// The number at `path` under `json`, or nothing when a key is missing or not a number.
std::optional<double> Get(const Json& json, std::initializer_list<const char*> path) {
  const Json* node = &json;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &(*node)[key];
  }
  if (!node->is_number()) return std::nullopt;
  return node->get<double>();
}

// The mean of a {"count", "mean", ...} summary, or nothing when it counts nothing.
std::optional<double> Mean(const Json& json, std::initializer_list<const char*> path) {
  const Json* node = &json;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return std::nullopt;
    node = &(*node)[key];
  }
  const std::optional<double> count = Get(*node, {"count"});
  if (!count || *count < 1.0) return std::nullopt;
  return Get(*node, {"mean"});
}

Row MakeRow(const Check& check, std::optional<double> value) {
  Row row{check.figure, "-", check.reference, "n/a", check.source};
  if (!value || !std::isfinite(*value)) return row;
  const double shown = *value * check.scale;
  // "1.35 m/s", "61.2 %", but "64.1°" and a bare "0.80".
  const std::string_view unit(check.unit);
  const char* separator = (unit.empty() || unit == "°") ? "" : " ";
  row.measured = fmt::format("{:.{}f}{}{}", shown, check.decimals, separator, unit);
  const bool above = check.hi_open ? shown >= check.hi : shown > check.hi + kRangeSlack;
  row.status = (shown < check.lo - kRangeSlack || above) ? "outside" : "within";
  return row;
}

// The body height of actor `id` in trace.json, when there is one.
std::optional<double> BodyHeight(const Json* trace, const std::string& id) {
  if (trace == nullptr || !trace->is_object() || !trace->contains("actors")) return std::nullopt;
  const Json& actors = (*trace)["actors"];
  if (!actors.is_array()) return std::nullopt;
  for (const Json& actor : actors) {
    if (actor.is_object() && actor.value("id", std::string()) == id) {
      return Get(actor, {"body", "height"});
    }
  }
  return std::nullopt;
}

std::optional<double> Ratio(std::optional<double> a, std::optional<double> b) {
  if (!a || !b || !(*b > 0.0)) return std::nullopt;
  return *a / *b;
}

std::optional<double> Negated(std::optional<double> a) {
  if (!a) return std::nullopt;
  return -*a;
}

// The realism rows of one actor of metrics.json; `trace` (may be null) gives the body height.
std::vector<Row> ActorRows(const Json& actor, const Json* trace) {
  const std::string id = actor.value("id", std::string());
  const Json empty = Json::object();
  const Json& anim = actor.contains("animation") ? actor["animation"] : empty;
  const std::optional<double> joints_inside =
      anim.contains("joints_inside") && anim["joints_inside"].is_array()
          ? std::optional<double>(static_cast<double>(anim["joints_inside"].size()))
          : std::nullopt;
  // Ranges, references and sources: human-locomotion-data.md (§ = its section), DESIGN.md.
  const std::vector<std::pair<Check, std::optional<double>>> checks = {
      {{"Walking speed", "m/s", 2, 1.0, 1.27, 1.46, false, "1.27–1.46 m/s",
        "§3 Comfortable gait speed (Bohannon 1997)"},
       Get(actor, {"gait", "speed_mps"})},
      {{"Cadence", "steps/min", 1, 1.0, 108.0, 126.0, false, "117 ± 9 steps/min",
        "§3 Self-selected cadence (PMC10851523)"},
       Get(actor, {"gait", "cadence_steps_per_min"})},
      {{"Step length / body height", "H", 3, 1.0, 0.41, 0.45, false, "0.41–0.45 H",
        "§3 Step length / height (secondary sources)"},
       Ratio(Get(actor, {"gait", "step_length_median_m"}), BodyHeight(trace, id))},
      {{"Stance (footsteps)", "%", 1, 100.0, 59.0, 65.0, false, "~60 % (59–65 %)",
        "§3 Stance/swing split; Stance % vs speed (Kirtley; Perry; Adams & Victor)"},
       Get(actor, {"gait", "stance_fraction"})},
      {{"Double support (footsteps)", "%", 1, 100.0, 20.0, 25.0, false, "20–24 % (to 25 %)",
        "§3 Stance/swing split; double support (Kirtley; Perry; Adams & Victor)"},
       Get(actor, {"gait", "double_support_fraction"})},
      {{"Stance (posed contacts)", "%", 1, 100.0, 59.0, 65.0, false, "~60 % (59–65 %)",
        "§3 Stance/swing split; Stance % vs speed (Kirtley; Perry; Adams & Victor)"},
       Get(anim, {"stance_fraction"})},
      {{"Double support (posed contacts)", "%", 1, 100.0, 20.0, 25.0, false, "20–24 % (to 25 %)",
        "§3 Stance/swing split; double support (Kirtley; Perry; Adams & Victor)"},
       Get(anim, {"double_support_fraction"})},
      {{"Minimum toe clearance in normal swing", "cm", 2, 100.0, 1.4, 2.4, false, "1.9 ± 0.5 cm",
        "§3 Minimum toe clearance in swing (Moosabhoy & Gard 2006)"},
       Get(anim, {"min_toe_clearance_m"})},
      {{"Lead crossing fraction", "", 2, 1.0, 0.75, 0.85, false, "0.80 ± 0.05",
        "§1 Lead foot over the obstacle at ~80% of its swing (Sparrow et al. 1996, as assumed by "
        "Gillies & Dodgson)"},
       Mean(actor, {"crossing_fractions", "lead"})},
      {{"Trail crossing fraction", "", 2, 1.0, 0.30, 0.40, false, "0.35 ± 0.05",
        "§1 Lead foot over the obstacle at ~80% of its swing (trail ~35%; Sparrow et al. 1996)"},
       Mean(actor, {"crossing_fractions", "trail"})},
      {{"Lead toe clearance over obstacles (posed)", "m", 3, 1.0, 0.15, 0.18, false, "0.15–0.18 m",
        "§1 Lead toe clearance (Kuo et al. 2022) and the derived check"},
       Mean(anim, {"clearances_m", "lead"})},
      {{"Trail toe clearance over obstacles (posed)", "m", 3, 1.0, 0.13, 0.15, false, "0.13–0.15 m",
        "§1 Trail toe clearance (Kuo et al. 2022)"},
       Mean(anim, {"clearances_m", "trail"})},
      {{"Hip peak flexion", "°", 1, 1.0, 20.0, 30.0, false, "20–30°",
        "§3 Hip angle (podiapaedia; physio-pedia)"},
       Get(anim, {"hip", "flexion_max_deg"})},
      {{"Hip peak extension", "°", 1, 1.0, 5.0, 15.0, false, "~10° (5–15°)",
        "§3 Hip angle (podiapaedia; physio-pedia)"},
       Negated(Get(anim, {"hip", "angle_min_deg"}))},
      {{"Knee flexion in loading", "°", 1, 1.0, 15.0, 20.0, false, "15–20°",
        "§3 Knee angle (podiapaedia; physio-pedia)"},
       Get(anim, {"knee", "loading_peak_deg"})},
      {{"Knee peak flexion in swing", "°", 1, 1.0, 60.0, 70.0, false, "60–70°",
        "§3 Knee angle (podiapaedia; physio-pedia)"},
       Get(anim, {"knee", "swing_peak_deg"})},
      {{"Knee least flexion (hyperextension)", "°", 1, 1.0, 0.0, 5.0, false, "0–5°, never below 0",
        "§3 Knee angle (~0–5° at contact)"},
       Get(anim, {"knee", "min_deg"})},
      {{"Ankle plantarflexion at toe-off", "°", 1, 1.0, 20.0, 25.0, false, "20–25°",
        "§3 Ankle angle (podiapaedia; physio-pedia)"},
       Get(anim, {"ankle_toe_off_plantarflexion_deg"})},
      {{"Foot skate per contact, max", "mm", 2, 1.0, 0.0, 1.0, true, "< 1 mm",
        "the realism issue (DESIGN.md: zero foot skate)"},
       Get(anim, {"skate_mm", "max"})},
      {{"Joints inside obstacles", "", 0, 1.0, 0.0, 0.0, false, "none",
        "the realism issue (no joint inside an obstacle)"},
       joints_inside},
  };
  std::vector<Row> rows;
  for (const auto& [check, value] : checks) rows.push_back(MakeRow(check, value));
  return rows;
}

// Display width of UTF-8 text: its code points (every character used here is one column wide).
std::size_t Width(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string Pad(const std::string& text, std::size_t width) {
  return text + std::string(width > Width(text) ? width - Width(text) : 0, ' ');
}

std::string PlainTable(const std::vector<Row>& rows) {
  const std::vector<std::string> header = {"figure", "measured", "human reference", "status",
                                           "source"};
  std::vector<std::vector<std::string>> cells = {header};
  for (const Row& r : rows)
    cells.push_back({r.figure, r.measured, r.reference, r.status, r.source});
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& line : cells) {
    for (std::size_t c = 0; c < line.size(); ++c) widths[c] = std::max(widths[c], Width(line[c]));
  }
  std::string out;
  for (const auto& line : cells) {
    std::string text = " ";
    for (std::size_t c = 0; c < line.size(); ++c) {
      text += " " + (c + 1 < line.size() ? Pad(line[c], widths[c]) + " " : line[c]);
    }
    out += text + "\n";
  }
  return out;
}

std::string MarkdownTable(const std::vector<Row>& rows) {
  std::string out =
      "| figure | measured | human reference | status | source |\n|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    out += fmt::format("| {} | {} | {} | {} | {} |\n", r.figure, r.measured, r.reference, r.status,
                       r.source);
  }
  return out;
}

struct Tally {
  int within = 0;
  int judged = 0;
  std::vector<std::string> outside;
};

Tally Count(const std::vector<Row>& rows) {
  Tally t;
  for (const Row& r : rows) {
    if (r.status == "n/a") continue;
    ++t.judged;
    if (r.status == "within") {
      ++t.within;
    } else {
      t.outside.push_back(r.figure);
    }
  }
  return t;
}

std::string TallyText(const Tally& t) {
  return fmt::format("{} of {} figures within the human reference range", t.within, t.judged);
}

// Every actor's table, one after the other; empty when `metrics` has no actor list.
std::string TableFor(const Json& metrics, const Json* trace, bool markdown) {
  if (!metrics.is_object() || !metrics.contains("actors") || !metrics["actors"].is_array()) {
    return {};
  }
  std::string out;
  for (const Json& actor : metrics["actors"]) {
    if (!actor.is_object()) continue;
    const std::vector<Row> rows = ActorRows(actor, trace);
    const std::string id = actor.value("id", std::string("?"));
    const std::string tally = TallyText(Count(rows));
    if (!out.empty()) out += "\n";
    if (markdown) {
      out += fmt::format("### {}\n\n{}.\n\n{}", id, tally, MarkdownTable(rows));
    } else {
      out += fmt::format("{}: {}\n{}", id, tally, PlainTable(rows));
    }
  }
  return out;
}

// metrics.json parsed, or nothing (after printing why) when it is missing or not a metrics file.
std::optional<Json> LoadMetrics(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    PrintError(fmt::format("{}: not a folder (expected the output folder of `tauwalk run`)", dir));
    return std::nullopt;
  }
  const fs::path path = fs::path(dir) / "metrics.json";
  const std::optional<std::string> text = ReadFileBytes(path);
  if (!text) {
    PrintError(
        fmt::format("{}: cannot read it (run `tauwalk run -o {}` first)", path.string(), dir));
    return std::nullopt;
  }
  Json json = Json::parse(*text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) {
    PrintError(fmt::format("{}: not valid JSON", path.string()));
    return std::nullopt;
  }
  if (json.value("format", std::string()) != kMetricsFormat || !json.contains("actors") ||
      !json["actors"].is_array()) {
    PrintError(fmt::format("{}: expected a {} file with an \"actors\" list", path.string(),
                           kMetricsFormat));
    return std::nullopt;
  }
  return json;
}

}  // namespace

std::string FormatRealismTable(const std::string& metrics_json, const std::string& trace_json,
                               bool markdown) {
  const Json metrics = Json::parse(metrics_json, nullptr, false);
  const Json trace = Json::parse(trace_json, nullptr, false);
  return TableFor(metrics, trace.is_discarded() ? nullptr : &trace, markdown);
}

std::string FormatRealismSummary(const std::string& metrics_json, const std::string& trace_json) {
  const Json metrics = Json::parse(metrics_json, nullptr, false);
  const Json trace = Json::parse(trace_json, nullptr, false);
  if (metrics.is_discarded() || !metrics.contains("actors") || !metrics["actors"].is_array()) {
    return {};
  }
  std::string out = "realism (the table: tauwalk realism DIR):\n";
  for (const Json& actor : metrics["actors"]) {
    if (!actor.is_object()) continue;
    const Tally tally = Count(ActorRows(actor, trace.is_discarded() ? nullptr : &trace));
    // The first few figures outside their range, so the line stays one line.
    std::string outside;
    const std::size_t named = std::min(tally.outside.size(), kSummaryNamedFigures);
    for (std::size_t i = 0; i < named; ++i) {
      outside += (i == 0 ? "" : ", ") + tally.outside[i];
    }
    if (tally.outside.size() > named) {
      outside += fmt::format(" and {} more", tally.outside.size() - named);
    }
    out += fmt::format("  {}: {}{}\n", actor.value("id", std::string("?")), TallyText(tally),
                       outside.empty() ? "" : "; outside: " + outside);
  }
  return out;
}

std::vector<io::ReportRealismTable> RealismTables(const std::string& metrics_json,
                                                  const std::string& trace_json) {
  const Json metrics = Json::parse(metrics_json, nullptr, false);
  const Json trace = Json::parse(trace_json, nullptr, false);
  std::vector<io::ReportRealismTable> tables;
  if (metrics.is_discarded() || !metrics.contains("actors") || !metrics["actors"].is_array()) {
    return tables;
  }
  for (const Json& actor : metrics["actors"]) {
    if (!actor.is_object()) continue;
    const std::vector<Row> rows = ActorRows(actor, trace.is_discarded() ? nullptr : &trace);
    const Tally tally = Count(rows);
    io::ReportRealismTable table;
    table.actor = actor.value("id", std::string("?"));
    table.within = tally.within;
    table.judged = tally.judged;
    for (const Row& r : rows) {
      table.rows.push_back({r.figure, r.measured, r.reference, r.status, r.source});
    }
    tables.push_back(std::move(table));
  }
  return tables;
}

int RealismCommand(const RealismOptions& options) {
  const std::optional<Json> metrics = LoadMetrics(options.dir);
  if (!metrics) return kExitBadInput;
  // trace.json only adds the body height (step length / H); without it that row is n/a.
  const Json trace =
      Json::parse(ReadFileBytes(fs::path(options.dir) / "trace.json").value_or(""), nullptr, false);
  fmt::print("{}", TableFor(*metrics, trace.is_discarded() ? nullptr : &trace, options.markdown));
  return kExitOk;
}

}  // namespace tauwalk::cli
