#include "tauwalk/io/trajectories_csv.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "tauwalk/eval/trajectories.h"

namespace tauwalk::io {
namespace {

// To the millimetre, with -0 written as 0.
double Millimetres(double x) {
  const double rounded = std::round(x * 1e3) / 1e3;
  return rounded == 0.0 ? 0.0 : rounded;
}

}  // namespace

std::string TrajectoriesToCsv(const record::RunRecord& run, double rate_hz) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "t,id,x,z,vx,vz\n");
  eval::ForEachTrajectorySample(run, rate_hz, [&](const eval::TrajectorySample& s) {
    fmt::format_to(std::back_inserter(out), "{:.6f},{},{:.3f},{:.3f},{:.3f},{:.3f}\n", s.t_s,
                   run.actors[s.actor].name, Millimetres(s.position.x()),
                   Millimetres(s.position.y()), Millimetres(s.velocity.x()),
                   Millimetres(s.velocity.y()));
  });
  return fmt::to_string(out);
}

}  // namespace tauwalk::io
