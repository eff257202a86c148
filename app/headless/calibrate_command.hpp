#pragma once
#include <QStringList>

namespace sins::headless {

/// `calibrate --input FILE [--format auto|csv|raw|session] --out cal.json [--c-header cal.h]
/// [--ini cal.ini] [--model auto|offset|diagonal|full]`: magnetometer hard/soft-iron fit with
/// metrics and the acceptance verdict. Exit 0 accepted, 2 rejected (files still written, marked
/// rejected), 1 error (no file written).
int runCalibrate(const QStringList& args);

}  // namespace sins::headless
