#pragma once
// The track CSV of `fuse` and `demo`: one row per IMU sample (columns in docs/headless.md), and
// the running statistics that go into summary.json.
#include <QJsonObject>

#include <cstdint>
#include <string>

#include "core/pipeline/fusion_pipeline.hpp"

namespace sins::headless {

/// Header line (with its newline).
std::string trackCsvHeader();
/// Appends one row (with its newline) for one pipeline step.
void appendTrackRow(std::string& out, const pipeline::FusionSample& s);

/// Statistics over every step, for the summary.
class TrackStats {
 public:
  void add(const pipeline::FusionSample& s);
  std::uint64_t rows() const { return rows_; }
  std::uint64_t nonFiniteRows() const { return non_finite_rows_; }
  bool everAligned() const { return aligned_; }
  const pipeline::FusionSample& last() const { return last_; }
  /// "track" object: times, alignment, final attitude/position, ZUPT share, non-finite rows.
  QJsonObject toJson() const;

 private:
  std::uint64_t rows_ = 0;
  std::uint64_t non_finite_rows_ = 0;
  std::uint64_t zupt_rows_ = 0;
  std::uint64_t input_rejected_rows_ = 0;
  bool aligned_ = false;
  bool aligned_at_rest_ = false;
  double t_first_s_ = 0.0;
  double t_aligned_s_ = 0.0;
  double max_speed_m_s_ = 0.0;
  pipeline::FusionSample last_;
};

/// "pipeline" object: AHRS and pipeline counters, gate statistics.
QJsonObject pipelineCountersJson(const pipeline::FusionPipeline& p);
/// "settings" object: mode, frame, gates, DR profile name.
QJsonObject pipelineSettingsJson(const pipeline::PipelineParams& p, const std::string& profile);

}  // namespace sins::headless
