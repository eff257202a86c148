#pragma once
#include <QStringList>

namespace sins::headless {

/// `upload --port DEVICE --calibration FILE [--motioncal]`: sends a calibration file (any format
/// `calibrate` writes) to the device. The project's UPLOAD_CALIBRATION frame is read back and
/// compared bit for bit (as the GUI does); --motioncal sends MotionCal's 68-byte packet instead
/// (boards with Adafruit/PJRC calibration code; that protocol has no read-back).
/// Exit 0 uploaded (and verified), 1 error.
int runUpload(const QStringList& args);

}  // namespace sins::headless
