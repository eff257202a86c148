#include "ui/plot/axis_ticks.hpp"

#include <algorithm>
#include <cmath>

namespace sins::ui::plot {

double niceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw))
    return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double mantissa = raw / power;  // in [1, 10)
  double nice = 10.0;
  for (double candidate : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (mantissa <= candidate * 1.0000001) {
      nice = candidate;
      break;
    }
  }
  return nice * power;
}

namespace {

std::vector<double> ticksInside(double lo, double hi, double step) {
  std::vector<double> values;
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last && values.size() < 1000; k += 1.0)
    values.push_back(k * step);  // an integer times the step: no accumulated error
  return values;
}

}  // namespace

AxisTicks niceTicks(double lo, double hi, int target_count) {
  AxisTicks ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    ticks.lo = std::isfinite(lo) ? lo : 0.0;
    ticks.hi = ticks.lo + 1.0;
  } else {
    ticks.lo = lo;
    ticks.hi = hi;
  }
  ticks.step = niceStep((ticks.hi - ticks.lo) / std::max(1, target_count - 1));
  ticks.values = ticksInside(ticks.lo, ticks.hi, ticks.step);
  return ticks;
}

AxisTicks niceRange(double lo, double hi, int target_count) {
  AxisTicks ticks = niceTicks(lo, hi, target_count);
  ticks.lo = std::floor(ticks.lo / ticks.step + 1e-9) * ticks.step;
  ticks.hi = std::ceil(ticks.hi / ticks.step - 1e-9) * ticks.step;
  ticks.values = ticksInside(ticks.lo, ticks.hi, ticks.step);
  return ticks;
}

QString tickLabel(double value, double step) {
  if (!std::isfinite(value))
    return QStringLiteral("—");
  if (std::abs(value) < 1e-6 * std::abs(step))
    return QStringLiteral("0");
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (magnitude >= 1e6 || std::abs(step) < 1e-5) {
    const double digits = std::floor(std::log10(std::abs(value))) - std::floor(std::log10(step));
    return QString::number(value, 'g', std::clamp(static_cast<int>(digits) + 2, 1, 15));
  }
  // Decimals: the fewest that show every multiple of the step exactly (0.25 needs two).
  int decimals = 0;
  while (decimals < 10) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled))
      break;
    ++decimals;
  }
  return QString::number(value, 'f', decimals);
}

}  // namespace sins::ui::plot
