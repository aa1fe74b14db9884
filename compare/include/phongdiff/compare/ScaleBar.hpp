#pragma once
// Tick positions and labels of the heatmap's scale bar.
#include <string>
#include <vector>

namespace phongdiff::compare {

// "0", "0.5", "0.025", "0.004", "1.2e-4", "1e-6": plain from 1e-3 up, else two
// significant digits with a short exponent (no "+", no leading zeros).
std::string formatTick(double value);

// 0, step, 2 step, ... <= full with step 1, 2 or 5 x 10^k, 3 to 7 ticks.
std::vector<double> linearTicks(double full);

// The powers of ten in [lo, hi] (every second one past 9 decades); with fewer
// than two of them, lo and hi are added.
std::vector<double> logTicks(double lo, double hi);

}  // namespace phongdiff::compare
