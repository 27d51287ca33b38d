// `tauwalk realism DIR`: the figures of a run's metrics.json next to what people measurably do
// (eval/realism.h judges them), and the one-line-per-actor digest `tauwalk run` prints. The folder's
// metrics.json is read back into the typed figures (io/metrics_json.h) and judged the same way as
// during the run, so the table always shows what is on disk.
#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "diagnostics.h"
#include "exit_codes.h"
#include "file_bytes.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/io/trace_json.h"

namespace tauwalk::cli {
namespace {

namespace fs = std::filesystem;

// How many figures outside their range `tauwalk run`'s summary names per actor.
constexpr std::size_t kSummaryNamedFigures = 3;

// Display width of UTF-8 text: its code points (every character used here is one column wide).
std::size_t Width(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

std::string Pad(const std::string& text, std::size_t width) {
  return text + std::string(width > Width(text) ? width - Width(text) : 0, ' ');
}

std::string PlainTable(const std::vector<eval::RealismRow>& rows) {
  const std::vector<std::string> header = {"figure", "measured", "human reference", "status",
                                           "source"};
  std::vector<std::vector<std::string>> cells = {header};
  for (const eval::RealismRow& r : rows) {
    cells.push_back({r.figure, r.measured, r.range.reference, eval::RealismStatusName(r.status),
                     r.range.source});
  }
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

std::string MarkdownTable(const std::vector<eval::RealismRow>& rows) {
  std::string out =
      "| figure | measured | human reference | status | source |\n|---|---|---|---|---|\n";
  for (const eval::RealismRow& r : rows) {
    out += fmt::format("| {} | {} | {} | {} | {} |\n", r.figure, r.measured, r.range.reference,
                       eval::RealismStatusName(r.status), r.range.source);
  }
  return out;
}

std::string TallyText(const eval::RealismTable& t) {
  return fmt::format("{} of {} figures within the human reference range", t.within, t.judged);
}

// The judged figures of the run in `dir`, or nothing (after printing why) when its metrics.json is
// missing or not a metrics file.
std::optional<std::vector<eval::RealismTable>> LoadRealism(const std::string& dir) {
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
  const Result<io::MetricsDocument> doc = io::MetricsFromJson(*text, path.string());
  if (!doc.ok()) {
    PrintErrors(doc.errors());
    return std::nullopt;
  }
  // trace.json only adds the body heights (step length / H); without it that row is n/a.
  std::vector<std::string> ids;
  for (const eval::ActorMetrics& actor : doc->metrics.actors) ids.push_back(actor.id);
  const std::vector<std::optional<double>> heights = io::BodyHeightsFromTraceJson(
      ReadFileBytes(fs::path(dir) / "trace.json").value_or(""), ids);
  return eval::JudgeRealism(doc->metrics, doc->animation, heights);
}

}  // namespace

std::string FormatRealismTable(const std::vector<eval::RealismTable>& tables, bool markdown) {
  std::string out;
  for (const eval::RealismTable& table : tables) {
    const std::string tally = TallyText(table);
    if (!out.empty()) out += "\n";
    if (markdown) {
      out += fmt::format("### {}\n\n{}.\n\n{}", table.actor, tally, MarkdownTable(table.rows));
    } else {
      out += fmt::format("{}: {}\n{}", table.actor, tally, PlainTable(table.rows));
    }
  }
  return out;
}

std::string FormatRealismSummary(const std::vector<eval::RealismTable>& tables) {
  std::string out = "realism (the table: tauwalk realism DIR):\n";
  for (const eval::RealismTable& table : tables) {
    const std::vector<std::string> figures = table.OutsideFigures();
    // The first few figures outside their range, so the line stays one line.
    std::string outside;
    const std::size_t named = std::min(figures.size(), kSummaryNamedFigures);
    for (std::size_t i = 0; i < named; ++i) outside += (i == 0 ? "" : ", ") + figures[i];
    if (figures.size() > named) outside += fmt::format(" and {} more", figures.size() - named);
    out += fmt::format("  {}: {}{}\n", table.actor, TallyText(table),
                       outside.empty() ? "" : "; outside: " + outside);
  }
  return out;
}

int RealismCommand(const RealismOptions& options) {
  const std::optional<std::vector<eval::RealismTable>> tables = LoadRealism(options.dir);
  if (!tables) return kExitBadInput;
  fmt::print("{}", FormatRealismTable(*tables, options.markdown));
  return kExitOk;
}

}  // namespace tauwalk::cli
