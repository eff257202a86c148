#pragma once
#include <QStringList>

namespace sins::headless {

/// `demo [--out-dir DIR] [--seed N] [--mode seed|mekf] [--frame initial|enu|ned]`: the built-in
/// simulated device end to end (calibration tumble -> calibrate -> chair circle -> fuse ->
/// report). Exit 0 when the errors meet the bars, 2 when not, 1 on an error.
int runDemo(const QStringList& args);

}  // namespace sins::headless
