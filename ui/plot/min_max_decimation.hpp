#pragma once
// Decimation for drawing: per pixel column keep the first, minimum, maximum and last sample, in
// the order they occurred (the "M4" rule). A line drawn through them covers exactly the pixels the
// full-rate line would, so spikes survive and the last plotted point is the last sample.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sins::ui::plot {

struct PlotPoint {
  double t = 0.0;
  double v = 0.0;
};

/// Samples i in [begin, end) with times t(i) (non-decreasing) and values v(i); non-finite values
/// are skipped. Columns split [t0, t1] evenly. When there are no more than 4 samples per column
/// on average (or columns <= 0) every finite sample is returned unchanged.
template <typename TimeAt, typename ValueAt>
std::vector<PlotPoint> decimateMinMax(std::size_t begin, std::size_t end, TimeAt t, ValueAt v,
                                      double t0, double t1, int columns) {
  std::vector<PlotPoint> out;
  if (end <= begin)
    return out;
  const std::size_t n = end - begin;
  if (columns <= 0 || n <= static_cast<std::size_t>(columns) * 4 || !(t1 > t0)) {
    out.reserve(n);
    for (std::size_t i = begin; i < end; ++i) {
      const double value = v(i);
      if (std::isfinite(value))
        out.push_back({t(i), value});
    }
    return out;
  }
  out.reserve(static_cast<std::size_t>(columns) * 4 + 4);
  const double per_column = columns / (t1 - t0);
  std::size_t i = begin;
  while (i < end) {
    const double column = std::floor((t(i) - t0) * per_column);
    // Times do not decrease, so sample i stays in this column while its position is below the
    // column's end: the same test as floor() == column, without a floor per sample.
    const double column_end = column + 1.0;
    std::size_t first = end, last = end, lo = end, hi = end;
    double lo_v = 0.0, hi_v = 0.0;
    for (; i < end; ++i) {
      if (!((t(i) - t0) * per_column < column_end))
        break;
      const double value = v(i);
      if (!std::isfinite(value))
        continue;
      if (first == end) {
        first = lo = hi = i;
        lo_v = hi_v = value;
      }
      last = i;
      if (value < lo_v) {
        lo = i;
        lo_v = value;
      }
      if (value > hi_v) {
        hi = i;
        hi_v = value;
      }
    }
    if (first == end)
      continue;
    const std::size_t picks[4] = {first, std::min(lo, hi), std::max(lo, hi), last};
    std::size_t previous = end;
    for (std::size_t k : picks) {
      if (k == previous)
        continue;
      out.push_back({t(k), v(k)});
      previous = k;
    }
  }
  return out;
}

}  // namespace sins::ui::plot
