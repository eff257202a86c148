#pragma once
// The position part of `evaluate`: the closure of a track (its last position against its first,
// the error of a closed loop) and, with a reference position file, the RMSE after the 2-D rigid
// alignment a dead-reckoning frame needs (core/analysis/track_error.hpp).
#include <QJsonObject>
#include <QString>

namespace sins::headless {

struct TrackPositionEvaluation {
  bool ok = false;
  QString error;     ///< why not (names the file)
  QJsonObject json;  ///< "closure" and, with a reference, "reference"
  QString text;      ///< lines for stdout
};

/// track_path: a fuse track (t,px,py,pz; rows with dr_active = 0 left out). reference_path:
/// t,px,py[,pz], or empty for the closure only.
TrackPositionEvaluation evaluateTrackPositions(const QString& track_path,
                                               const QString& reference_path);

}  // namespace sins::headless
