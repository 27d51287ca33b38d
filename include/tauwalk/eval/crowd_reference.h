// What people do in the crowd experiments, in one place: the laboratory data and the pass criteria
// `tauwalk experiments` holds a run against, each row citing its source as
// /work/shared/reference/pedestrian-flow-data.md does (§ numbers are that file's).
#pragma once

#include <span>
#include <string_view>

namespace tauwalk::eval::crowd_reference {

// A measured flow through a bottleneck: J in [flow_lo, flow_hi] (a single value: lo == hi).
struct BottleneckFlow {
  std::string_view source;
  double width_m;
  double flow_lo, flow_hi;  // [1/s]
};

// §1, laboratory experiments, steady state, as transcribed in JuPedSim's validation data [V].
inline constexpr BottleneckFlow kBottleneckFlows[] = {
    {"Seyfried 2009", 0.8, 1.29, 1.29},  {"Seyfried 2009", 0.9, 1.67, 1.67},
    {"Seyfried 2009", 1.0, 1.90, 1.90},  {"Seyfried 2009", 1.1, 2.12, 2.12},
    {"Seyfried 2009", 1.2, 2.36, 2.36},  {"Liddle 2011", 0.9, 1.59, 1.59},
    {"Liddle 2011", 1.0, 1.83, 1.83},    {"Liddle 2011", 1.1, 1.99, 1.99},
    {"Liddle 2011", 1.2, 2.31, 2.31},    {"Liddle 2011", 1.4, 2.71, 2.71},
    {"Liddle 2011", 1.6, 2.84, 2.84},    {"Liddle 2011", 1.8, 3.55, 3.55},
    {"Liddle 2011", 2.0, 3.55, 3.55},    {"Liddle 2011", 2.2, 4.06, 4.06},
    {"Liddle 2011", 2.5, 5.12, 5.12},    {"Kretz 2006", 0.4, 0.88, 0.90},
    {"Kretz 2006", 0.6, 1.12, 1.12},     {"Kretz 2006", 0.8, 1.39, 1.46},
    {"Kretz 2006", 1.0, 1.71, 2.02},     {"Kretz 2006", 1.2, 2.03, 2.29},
    {"Nagai 2006", 0.8, 1.74, 1.74},     {"Nagai 2006", 1.2, 2.58, 2.58},
    {"Nagai 2006", 1.6, 3.26, 3.26},     {"Nagai 2006", 2.0, 3.87, 3.87},
    {"Muller 1981", 0.6, 1.48, 1.48},    {"Muller 1981", 0.9, 2.26, 2.26},
    {"Muller 1981", 1.2, 2.75, 2.75},    {"Muller 1981", 1.5, 3.57, 3.57},
    {"Muller 1981", 1.8, 3.82, 3.82},    {"Daamen 2010", 0.5, 1.06, 1.11},
    {"Daamen 2010", 0.85, 2.28, 2.35},   {"Daamen 2010", 1.0, 2.54, 2.77},
    {"Daamen 2010", 1.1, 2.47, 2.62},    {"Daamen 2010", 1.65, 3.59, 3.90},
    {"Daamen 2010", 2.75, 5.68, 6.47},
};

// The mean of the data sets' values (each range's middle) at exactly this width; NaN when no set
// measured it. The bottleneck sweep's error is taken against it. [1/s]
double ReferenceBottleneckFlow(double width_m);

// §1: the regulatory floor at 1.4 m (1.33 /(m·s), IMO MSC/Circ.1238) and issue 15's target band.
inline constexpr double kBottleneck14Floor = 1.86;       // [1/s]
inline constexpr double kBottleneck14AimLo = 2.2, kBottleneck14AimHi = 3.2;  // [1/s]
// §4, JuPedSim's bottleneck test: mean absolute flow error over the sweep. [1/s]
inline constexpr double kBottleneckMaxMeanError = 0.5;

// §2, Weidmann 1993: v(ρ) = v0 [1 - exp(-γ (1/ρ - 1/ρmax))] [V in Vadere]. [m/s]
inline constexpr double kWeidmannFreeSpeed = 1.34;  // [m/s]
inline constexpr double kWeidmannGamma = 1.913;     // [1/m²]
inline constexpr double kWeidmannJamDensity = 5.4;  // [1/m²]
double WeidmannSpeed(double density_per_m2);

// A speed measured at a density.
struct SpeedAtDensity {
  std::string_view source;
  double density_per_m2;
  double speed_mps;
};
// §2, Zhang et al. 2011, one-way corridor, Voronoi method [V data in JuPedSim].
inline constexpr SpeedAtDensity kZhang2011OneWay[] = {
    {"Zhang 2011", 0.5, 1.47}, {"Zhang 2011", 1.0, 1.29}, {"Zhang 2011", 1.5, 1.13},
    {"Zhang 2011", 2.0, 0.81}, {"Zhang 2011", 2.5, 0.44}, {"Zhang 2011", 3.0, 0.29},
    {"Zhang 2011", 3.5, 0.18}, {"Zhang 2011", 4.0, 0.13},
};
// §2, Zhang et al. 2012, two-way corridor [V data in JuPedSim].
inline constexpr SpeedAtDensity kZhang2012TwoWay[] = {
    {"Zhang 2012", 0.5, 1.44}, {"Zhang 2012", 1.0, 1.17}, {"Zhang 2012", 1.5, 0.87},
    {"Zhang 2012", 2.0, 0.68}, {"Zhang 2012", 2.5, 0.51}, {"Zhang 2012", 3.0, 0.43},
};

// Issue 15's corridor bands: between Weidmann and Zhang 2011 at each density, met within
// kCorridorSpeedTolerance.
struct SpeedBand {
  double density_per_m2;
  double lo, hi;  // [m/s]
};
inline constexpr SpeedBand kOneWaySpeedBands[] = {{1.0, 1.06, 1.29}, {2.0, 0.61, 0.81},
                                                  {3.0, 0.29, 0.33}};
inline constexpr double kCorridorSpeedTolerance = 0.15;  // [m/s]
// §2: peak specific flow of the one-way corridor (Weidmann 1.22, Zhang 2011 ~1.7 binned) and the
// level of the two-way one (Zhang 2012: 1.25-1.34), as issue 15 sets the bands. [1/(m·s)]
inline constexpr double kOneWayPeakSpecificFlowLo = 1.2, kOneWayPeakSpecificFlowHi = 2.0;
inline constexpr double kTwoWaySpecificFlowLo = 1.0, kTwoWaySpecificFlowHi = 1.4;

// §4, RiMEA 3.0 / 4.1 as JuPedSim and Vadere check them.
inline constexpr double kRimea1TimeLo = 26.0, kRimea1TimeHi = 34.0;  // [s]
inline constexpr double kRimea9RatioLo = 1.6, kRimea9RatioHi = 2.4;
// RiMEA 12's "congestion only before the first bottleneck", as tauwalk reads it: the steady
// classic density in front of the second door stays below this. [1/m²]
inline constexpr double kRimea12MostDensityBeforeSecond = 1.5;

}  // namespace tauwalk::eval::crowd_reference
