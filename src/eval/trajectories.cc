#include "tauwalk/eval/trajectories.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tauwalk::eval {

RecordedSpan SpanOf(const record::ActorRecord& actor) {
  if (actor.root.empty()) return RecordedSpan{};
  return RecordedSpan{actor.root.front().t, std::max(actor.root.back().t, actor.time_s)};
}

void ForEachTrajectorySample(const record::RunRecord& run, double rate_hz,
                             FunctionRef<void(const TrajectorySample&)> sample) {
  std::vector<RecordedSpan> spans;
  spans.reserve(run.actors.size());
  double last_end = -1.0;
  for (const record::ActorRecord& actor : run.actors) {
    spans.push_back(SpanOf(actor));
    last_end = std::max(last_end, spans.back().end_s);
  }
  if (last_end < 0.0 || !(rate_hz > 0.0)) return;
  const auto frames = static_cast<long long>(std::floor(last_end * rate_hz + 1e-9));
  for (long long k = 0; k <= frames; ++k) {
    const double t = static_cast<double>(k) / rate_hz;
    for (std::size_t i = 0; i < run.actors.size(); ++i) {
      const record::ActorRecord& actor = run.actors[i];
      if (t < spans[i].begin_s - 1e-9 || t > spans[i].end_s + 1e-9) continue;
      const record::RootKey root = record::RootAt(actor, t);
      const bool moving = t < actor.root.back().t;
      sample(TrajectorySample{t, i, root.position,
                              moving ? Vec2(root.speed * YawToDirection(root.yaw)) : Vec2::Zero()});
    }
  }
}

}  // namespace tauwalk::eval
