#pragma once
// The values that cross the worker/UI boundary, and how the worker makes them:
// FusionSettings (parameters panel) -> pipeline::PipelineParams, and
// pipeline::FusionSample (one fusion step) -> FusionFrame (what the views plot).
#include <QMetaType>
#include <QString>

#include <array>

#include "core/pipeline/fusion_pipeline.hpp"
#include "ui/model/fusion_frame.hpp"
#include "ui/model/fusion_settings.hpp"

namespace sins::ui {

/// The panel's settings laid over `base` (fields the panel does not show keep base's values).
/// Mapping: gate tolerances -> AhrsParams norm/dip tolerances; ZUPT off -> ZuptMode::kOff;
/// detector |a| / |omega| / variance -> the Skog MAG / ARE / MV detector alone; "combined" -> the
/// article's kinematic rules (acceleration unchanged, velocity unchanged; the pipeline default).
/// The panel's ZUPT thresholds have no one-to-one counterpart in DeadReckoningParams (the detectors
/// use a dimensionless gamma) and are kept at the pipeline's defaults.
pipeline::PipelineParams toPipelineParams(const FusionSettings& settings,
                                          const pipeline::PipelineParams& base = {});

/// What the worker actually runs after a settings change, sent back to the UI (and the tests).
struct AppliedParams {
  QString ahrs_mode;  ///< "seed" / "mekf"
  QString nav_frame;  ///< "initial" / "enu" / "ned"
  double acc_norm_tolerance_m_s2 = 0.0;
  double mag_norm_tolerance_uT = 0.0;
  double dip_tolerance_deg = 0.0;
  int zupt_mode = 0;      ///< dr::ZuptMode as int
  int detector_type = 0;  ///< dr::DetectorType as int
  bool baseline_cancellation = true;
  quint64 reinitialisations = 0;  ///< pipeline counter after applying
  /// The magnetometer calibration the pipeline applies (hard iron, uT), if any.
  bool mag_calibration_set = false;
  std::array<double, 3> mag_hard_iron_uT{};
};

AppliedParams summarise(const pipeline::PipelineParams& params,
                        const pipeline::PipelineCounters& counters);

/// One UI frame from one fusion step. `imu` is the sample that produced it (for the gravity
/// vector), `last_mag_uT` the newest magnetometer reading (zero: none yet).
FusionFrame toFusionFrame(const pipeline::FusionSample& sample, const ImuSample& imu,
                          const Eigen::Vector3d& last_mag_uT);

GateState toGateState(ahrs::GateDecision decision);
ZuptRule toZuptRule(std::uint8_t dr_zupt_rules);

}  // namespace sins::ui

Q_DECLARE_METATYPE(sins::ui::AppliedParams)
Q_DECLARE_METATYPE(sins::pipeline::FusionSample)
