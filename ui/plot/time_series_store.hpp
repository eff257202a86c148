#pragma once
// Bounded storage of a few traces sharing one time axis, at three resolutions:
//  - full rate: the newest `full_rate_capacity` samples (default 32768, about 16 s at 2 kHz);
//  - recent:    min/max buckets of `recent_bucket_s` (10 ms) for the newest `recent_capacity`
//               buckets (12000, 120 s);
//  - history:   min/max buckets for the whole session, starting at `history_bucket_s` (0.1 s);
//               when `history_capacity` (8192) is reached, neighbours merge and the width doubles.
// Memory is therefore fixed by the capacities: an hour (or a day) at 2 kHz uses the same bytes
// as the first two minutes. A window is served from the finest level that still covers it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ui/plot/min_max_decimation.hpp"
#include "ui/plot/ring_buffer.hpp"

namespace sins::ui::plot {

struct TimeSeriesStoreCapacity {
  std::size_t full_rate_capacity = 32768;  ///< samples
  std::size_t recent_capacity = 12000;     ///< buckets
  double recent_bucket_s = 0.01;           ///< seconds per recent bucket
  std::size_t history_capacity = 8192;     ///< buckets (even)
  double history_bucket_s = 0.1;           ///< initial seconds per history bucket
};

class TimeSeriesStore {
 public:
  explicit TimeSeriesStore(std::size_t trace_count, TimeSeriesStoreCapacity capacity = {});

  /// Appends one sample (values has trace_count() entries). A time older than the newest one is
  /// refused (counted in rejectedSamples()): time only goes forward within a session.
  bool append(double t_s, const float* values);
  void clear();

  std::size_t traceCount() const { return trace_count_; }
  std::size_t sampleCount() const { return samples_appended_; }
  std::size_t rejectedSamples() const { return rejected_; }
  bool empty() const { return full_t_.empty(); }
  double firstTime() const { return first_t_; }
  double lastTime() const { return full_t_.empty() ? 0.0 : full_t_.back(); }
  float lastValue(std::size_t trace) const { return full_v_[trace].back(); }
  double historyBucketSeconds() const { return history_.width_s; }
  std::size_t historyBucketCount() const { return history_.count; }

  /// Points of one trace in [t0, t1] decimated to `columns` pixel columns (min/max kept).
  std::vector<PlotPoint> extract(std::size_t trace, double t0, double t1, int columns) const;

  /// Full-rate samples in [t0, t1] (for CSV export): times and one row of values per sample.
  void fullRate(double t0, double t1, std::vector<double>& t,
                std::vector<std::vector<float>>& rows) const;

  /// Bytes held by the buffers: fixed by the capacities, independent of the session length.
  std::size_t reservedBytes() const;

 private:
  // One bucket level; buckets are closed once a sample falls past their width.
  struct Level {
    double width_s = 0.0;
    bool compacting = false;  // merge pairs when full (history) instead of dropping (recent)
    std::size_t capacity = 0;
    // Preallocated to `capacity`; a ring (recent, starts at head) or a plain array (history).
    std::vector<double> t_begin, t_end;
    std::vector<std::vector<float>> lo, hi;           // per trace
    std::vector<std::vector<std::uint8_t>> lo_first;  // per trace: min came before max
    std::size_t head = 0;
    std::size_t count = 0;
    // Open bucket.
    bool open = false;
    double open_begin = 0.0, open_end = 0.0;
    std::vector<float> open_lo, open_hi;
    std::vector<std::uint8_t> open_lo_first;

    std::size_t size() const { return count; }
    std::size_t at(std::size_t i) const { return compacting ? i : (head + i) % capacity; }
  };

  void initLevel(Level& level, double width_s, std::size_t capacity, bool compacting);
  void addToLevel(Level& level, double t, const float* values);
  void closeBucket(Level& level);
  void compact(Level& level);
  std::vector<PlotPoint> fromLevel(const Level& level, std::size_t trace, double t0, double t1,
                                   int columns) const;

  std::size_t trace_count_;
  TimeSeriesStoreCapacity capacity_;
  RingBuffer<double> full_t_;
  std::vector<RingBuffer<float>> full_v_;
  Level recent_;
  Level history_;
  double first_t_ = 0.0;
  std::size_t samples_appended_ = 0;
  std::size_t rejected_ = 0;
};

}  // namespace sins::ui::plot
