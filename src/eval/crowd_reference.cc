#include "tauwalk/eval/crowd_reference.h"

#include <cmath>
#include <limits>

namespace tauwalk::eval::crowd_reference {

double ReferenceBottleneckFlow(double width_m) {
  double sum = 0.0;
  int n = 0;
  for (const BottleneckFlow& row : kBottleneckFlows) {
    if (std::abs(row.width_m - width_m) > 1e-6) continue;
    sum += 0.5 * (row.flow_lo + row.flow_hi);
    ++n;
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

double WeidmannSpeed(double density_per_m2) {
  if (!(density_per_m2 > 0.0)) return kWeidmannFreeSpeed;
  if (density_per_m2 >= kWeidmannJamDensity) return 0.0;
  return kWeidmannFreeSpeed *
         (1.0 - std::exp(-kWeidmannGamma * (1.0 / density_per_m2 - 1.0 / kWeidmannJamDensity)));
}

}  // namespace tauwalk::eval::crowd_reference
