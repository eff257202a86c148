#pragma once
// Axis ticks at clean numbers (1, 2, 2.5 or 5 times a power of ten) and their labels, rounded
// to the step so that accumulated floating-point error never shows (zero is "0", not
// "2.78e-17").
#include <QString>

#include <vector>

namespace sins::ui::plot {

struct AxisTicks {
  double lo = 0.0;  ///< axis range (for niceRange, widened to whole steps)
  double hi = 1.0;
  double step = 0.2;           ///< distance between major ticks
  std::vector<double> values;  ///< major ticks inside [lo, hi], each an integer times step
};

/// The clean step nearest to `raw` (> 0) from 1, 2, 2.5, 5 × 10^k.
double niceStep(double raw);
/// Ticks inside the fixed range [lo, hi], about `target_count` of them.
AxisTicks niceTicks(double lo, double hi, int target_count);
/// [lo, hi] widened to whole clean steps, with its ticks (the automatic y range).
AxisTicks niceRange(double lo, double hi, int target_count);
/// The label of a tick: as many decimals as the step needs, and exactly "0" for zero.
QString tickLabel(double value, double step);

}  // namespace sins::ui::plot
