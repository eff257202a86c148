#include "ui/plot/time_series_store.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sins::ui::plot {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// First index in [0, n) whose key is >= value (keys non-decreasing).
template <typename KeyAt>
std::size_t lowerBound(std::size_t n, double value, KeyAt key) {
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (key(mid) < value)
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace

TimeSeriesStore::TimeSeriesStore(std::size_t trace_count, TimeSeriesStoreCapacity capacity)
    : trace_count_(trace_count), capacity_(capacity), full_t_(capacity.full_rate_capacity) {
  full_v_.reserve(trace_count_);
  for (std::size_t k = 0; k < trace_count_; ++k)
    full_v_.emplace_back(capacity_.full_rate_capacity);
  initLevel(recent_, capacity_.recent_bucket_s, capacity_.recent_capacity, false);
  initLevel(history_, capacity_.history_bucket_s,
            std::max<std::size_t>(2, capacity_.history_capacity), true);
}

void TimeSeriesStore::initLevel(Level& level, double width_s, std::size_t capacity,
                                bool compacting) {
  level.width_s = width_s;
  level.capacity = std::max<std::size_t>(1, capacity);
  level.compacting = compacting;
  level.t_begin.assign(level.capacity, 0.0);
  level.t_end.assign(level.capacity, 0.0);
  level.lo.assign(trace_count_, std::vector<float>(level.capacity, 0.0f));
  level.hi.assign(trace_count_, std::vector<float>(level.capacity, 0.0f));
  level.lo_first.assign(trace_count_, std::vector<std::uint8_t>(level.capacity, 0));
  level.open_lo.assign(trace_count_, kInf);
  level.open_hi.assign(trace_count_, -kInf);
  level.open_lo_first.assign(trace_count_, 1);
  level.head = 0;
  level.count = 0;
  level.open = false;
}

void TimeSeriesStore::clear() {
  full_t_.clear();
  for (auto& ring : full_v_)
    ring.clear();
  initLevel(recent_, capacity_.recent_bucket_s, capacity_.recent_capacity, false);
  initLevel(history_, capacity_.history_bucket_s,
            std::max<std::size_t>(2, capacity_.history_capacity), true);
  samples_appended_ = 0;
  rejected_ = 0;
  first_t_ = 0.0;
}

bool TimeSeriesStore::append(double t_s, const float* values) {
  if (!std::isfinite(t_s) || (!full_t_.empty() && t_s < full_t_.back())) {
    ++rejected_;
    return false;
  }
  if (full_t_.empty() && samples_appended_ == 0)
    first_t_ = t_s;
  full_t_.push(t_s);
  for (std::size_t k = 0; k < trace_count_; ++k)
    full_v_[k].push(values[k]);
  addToLevel(recent_, t_s, values);
  addToLevel(history_, t_s, values);
  ++samples_appended_;
  return true;
}

void TimeSeriesStore::addToLevel(Level& level, double t, const float* values) {
  if (level.open && t >= level.open_begin + level.width_s)
    closeBucket(level);
  if (!level.open) {
    level.open = true;
    level.open_begin = t;
    std::fill(level.open_lo.begin(), level.open_lo.end(), kInf);
    std::fill(level.open_hi.begin(), level.open_hi.end(), -kInf);
    std::fill(level.open_lo_first.begin(), level.open_lo_first.end(), 1);
  }
  level.open_end = t;
  for (std::size_t k = 0; k < trace_count_; ++k) {
    const float value = values[k];
    if (!std::isfinite(value))
      continue;
    // Whichever extreme was updated last happened last.
    if (value < level.open_lo[k]) {
      level.open_lo[k] = value;
      level.open_lo_first[k] = level.open_hi[k] == -kInf ? 1 : 0;
    }
    if (value > level.open_hi[k]) {
      level.open_hi[k] = value;
      level.open_lo_first[k] = 1;
    }
  }
}

void TimeSeriesStore::closeBucket(Level& level) {
  if (level.count == level.capacity && level.compacting)
    compact(level);
  std::size_t slot;
  if (level.count < level.capacity) {
    slot = level.at(level.count);
    ++level.count;
  } else {  // ring: overwrite the oldest
    slot = level.head;
    level.head = (level.head + 1) % level.capacity;
  }
  level.t_begin[slot] = level.open_begin;
  level.t_end[slot] = level.open_end;
  for (std::size_t k = 0; k < trace_count_; ++k) {
    level.lo[k][slot] = level.open_lo[k];
    level.hi[k][slot] = level.open_hi[k];
    level.lo_first[k][slot] = level.open_lo_first[k];
  }
  level.open = false;
}

void TimeSeriesStore::compact(Level& level) {
  const std::size_t pairs = level.count / 2;
  for (std::size_t i = 0; i < pairs; ++i) {
    const std::size_t a = 2 * i, b = 2 * i + 1;
    level.t_begin[i] = level.t_begin[a];
    level.t_end[i] = level.t_end[b];
    for (std::size_t k = 0; k < trace_count_; ++k) {
      const bool lo_from_a = level.lo[k][a] <= level.lo[k][b];
      const bool hi_from_a = level.hi[k][a] >= level.hi[k][b];
      const float lo = lo_from_a ? level.lo[k][a] : level.lo[k][b];
      const float hi = hi_from_a ? level.hi[k][a] : level.hi[k][b];
      std::uint8_t lo_first;
      if (lo_from_a == hi_from_a)
        lo_first = level.lo_first[k][lo_from_a ? a : b];
      else
        lo_first = lo_from_a ? 1 : 0;
      level.lo[k][i] = lo;
      level.hi[k][i] = hi;
      level.lo_first[k][i] = lo_first;
    }
  }
  if (level.count % 2 == 1) {  // the odd one out moves down unchanged
    const std::size_t from = level.count - 1;
    level.t_begin[pairs] = level.t_begin[from];
    level.t_end[pairs] = level.t_end[from];
    for (std::size_t k = 0; k < trace_count_; ++k) {
      level.lo[k][pairs] = level.lo[k][from];
      level.hi[k][pairs] = level.hi[k][from];
      level.lo_first[k][pairs] = level.lo_first[k][from];
    }
  }
  level.count = pairs + level.count % 2;
  level.width_s *= 2.0;
}

std::vector<PlotPoint> TimeSeriesStore::extract(std::size_t trace, double t0, double t1,
                                                int columns) const {
  if (full_t_.empty() || trace >= trace_count_)
    return {};
  if (t0 >= full_t_.front()) {
    const auto key = [this](std::size_t i) { return full_t_[i]; };
    const std::size_t begin = lowerBound(full_t_.size(), t0, key);
    const std::size_t end = lowerBound(full_t_.size(), std::nextafter(t1, 1e300), key);
    const auto& values = full_v_[trace];
    return decimateMinMax(
        begin, end, key, [&values](std::size_t i) { return double(values[i]); }, t0, t1, columns);
  }
  if (recent_.count > 0 && t0 >= recent_.t_begin[recent_.at(0)])
    return fromLevel(recent_, trace, t0, t1, columns);
  return fromLevel(history_, trace, t0, t1, columns);
}

std::vector<PlotPoint> TimeSeriesStore::fromLevel(const Level& level, std::size_t trace, double t0,
                                                  double t1, int columns) const {
  std::vector<PlotPoint> points;
  points.reserve(level.count * 2 + 64);
  const auto& lo = level.lo[trace];
  const auto& hi = level.hi[trace];
  const auto& lo_first = level.lo_first[trace];
  const std::size_t start =
      lowerBound(level.count, t0, [&level](std::size_t i) { return level.t_end[level.at(i)]; });
  for (std::size_t i = start; i < level.count; ++i) {
    const std::size_t s = level.at(i);
    if (level.t_begin[s] > t1)
      break;
    if (!(lo[s] <= hi[s]))
      continue;  // bucket held no finite value
    if (lo_first[s]) {
      points.push_back({level.t_begin[s], lo[s]});
      points.push_back({level.t_end[s], hi[s]});
    } else {
      points.push_back({level.t_begin[s], hi[s]});
      points.push_back({level.t_end[s], lo[s]});
    }
  }
  double last_closed_end = -std::numeric_limits<double>::infinity();
  if (level.count > 0)
    last_closed_end = level.t_end[level.at(level.count - 1)];
  // The open bucket's samples at full rate, so the newest plotted point is the newest sample.
  const auto key = [this](std::size_t i) { return full_t_[i]; };
  const double after = std::max(t0, std::nextafter(last_closed_end, 1e300));
  const std::size_t from = lowerBound(full_t_.size(), after, key);
  const auto& values = full_v_[trace];
  for (std::size_t i = from; i < full_t_.size() && full_t_[i] <= t1; ++i)
    if (std::isfinite(values[i]))
      points.push_back({full_t_[i], values[i]});
  return decimateMinMax(
      0, points.size(), [&points](std::size_t i) { return points[i].t; },
      [&points](std::size_t i) { return points[i].v; }, t0, t1, columns);
}

void TimeSeriesStore::fullRate(double t0, double t1, std::vector<double>& t,
                               std::vector<std::vector<float>>& rows) const {
  t.clear();
  rows.clear();
  for (std::size_t i = 0; i < full_t_.size(); ++i) {
    if (full_t_[i] < t0 || full_t_[i] > t1)
      continue;
    t.push_back(full_t_[i]);
    std::vector<float> row(trace_count_);
    for (std::size_t k = 0; k < trace_count_; ++k)
      row[k] = full_v_[k][i];
    rows.push_back(std::move(row));
  }
}

std::size_t TimeSeriesStore::reservedBytes() const {
  const auto level_bytes = [this](const Level& level) {
    return level.capacity * (2 * sizeof(double) + trace_count_ * (2 * sizeof(float) + 1));
  };
  return full_t_.capacity() * (sizeof(double) + trace_count_ * sizeof(float)) +
         level_bytes(recent_) + level_bytes(history_);
}

}  // namespace sins::ui::plot
