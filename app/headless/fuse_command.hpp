#pragma once
#include <QStringList>

namespace sins::headless {

/// `fuse --input FILE [--calibration cal.json] [--mode seed|mekf] [--frame initial|enu|ned]
/// [--profile NAME|FILE] [--tuning FILE] [--no-gates] [--out track.csv] [--summary summary.json]
/// [units]`: AHRS + dead reckoning over a recording. Exit 0, 1 (error), 2 (never aligned / NaN
/// output).
int runFuse(const QStringList& args);

}  // namespace sins::headless
