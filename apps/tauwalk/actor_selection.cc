#include "actor_selection.h"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <optional>

namespace tauwalk::cli {
namespace {

constexpr std::string_view kOption = "--animate";
// How many actor ids an error about an unknown id lists before "...".
constexpr std::size_t kIdsListed = 8;

std::string_view Trim(std::string_view s) {
  const std::size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const std::size_t end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

bool AllDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The value of a run of digits; nothing when it does not fit.
std::optional<std::size_t> ParseIndex(std::string_view digits) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

Error SelectionError(std::string message) {
  Error e;
  e.code = ErrorCode::kInvalidValue;
  e.message = fmt::format("{}: {}", kOption, message);
  return e;
}

std::string ActorCount(std::size_t n) {
  if (n == 0) return "the scene has no actors";
  return fmt::format("the scene has {} actor{} ({})", n, n == 1 ? "" : "s",
                     n == 1 ? std::string("index 0") : fmt::format("indices 0-{}", n - 1));
}

std::string IdList(const scene::SceneDesc& scene) {
  std::string out;
  for (std::size_t i = 0; i < scene.actors.size() && i < kIdsListed; ++i) {
    out += (i == 0 ? "" : ", ") + scene.actors[i].id;
  }
  if (scene.actors.size() > kIdsListed) out += ", ...";
  return out;
}

}  // namespace

Result<std::vector<bool>> ParseActorSelection(std::string_view list,
                                              const scene::SceneDesc& scene) {
  const std::size_t n = scene.actors.size();
  const std::string_view whole = Trim(list);
  if (whole == "all") return std::vector<bool>(n, true);
  if (whole == "none") return std::vector<bool>(n, false);
  if (whole.empty()) {
    return SelectionError(
        "an empty list: give all, none, or actor indices, ranges and ids, e.g. 0,3,10-19");
  }

  std::vector<bool> selected(n, false);
  std::vector<Error> errors;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    std::size_t end = list.find(',', begin);
    if (end == std::string_view::npos) end = list.size();
    const std::string_view entry = Trim(list.substr(begin, end - begin));
    begin = end + 1;

    if (entry.empty()) {
      errors.push_back(SelectionError(fmt::format("an empty entry in '{}'", list)));
      continue;
    }
    if (entry == "all" || entry == "none") {
      errors.push_back(SelectionError(
          fmt::format("'{}' stands alone, not as an entry of a list ('{}')", entry, list)));
      continue;
    }
    const std::size_t dash = entry.find('-');
    const bool is_index = AllDigits(entry);
    const bool is_range = dash != std::string_view::npos && AllDigits(entry.substr(0, dash)) &&
                          AllDigits(entry.substr(dash + 1));
    if (is_index || is_range) {
      const std::optional<std::size_t> first = ParseIndex(is_index ? entry : entry.substr(0, dash));
      const std::optional<std::size_t> last = is_index ? first : ParseIndex(entry.substr(dash + 1));
      if (!first || !last || *first >= n || *last >= n) {
        errors.push_back(SelectionError(
            fmt::format("'{}': actor index out of range: {}", entry, ActorCount(n))));
        continue;
      }
      if (*first > *last) {
        errors.push_back(SelectionError(
            fmt::format("'{}': a range runs from the lower index to the higher ({}-{})", entry,
                        *last, *first)));
        continue;
      }
      for (std::size_t i = *first; i <= *last; ++i) selected[i] = true;
      continue;
    }
    const auto actor = std::find_if(scene.actors.begin(), scene.actors.end(),
                                    [&](const scene::ActorDesc& a) { return a.id == entry; });
    if (actor == scene.actors.end()) {
      errors.push_back(SelectionError(
          fmt::format("'{}' is no actor's id, nor an index or a range of indices (actors: {})",
                      entry, n == 0 ? std::string("none") : IdList(scene))));
      continue;
    }
    selected[static_cast<std::size_t>(actor - scene.actors.begin())] = true;
  }
  if (!errors.empty()) return errors;
  return selected;
}

std::string FormatActorSelection(const std::vector<bool>& selected) {
  std::string out;
  for (std::size_t i = 0; i < selected.size();) {
    if (!selected[i]) {
      ++i;
      continue;
    }
    std::size_t last = i;
    while (last + 1 < selected.size() && selected[last + 1]) ++last;
    if (!out.empty()) out += ',';
    if (last >= i + 2) {
      out += fmt::format("{}-{}", i, last);
    } else {
      out += std::to_string(i);
      if (last == i + 1) out += fmt::format(",{}", last);
    }
    i = last + 1;
  }
  return out;
}

}  // namespace tauwalk::cli
