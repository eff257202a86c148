#pragma once
#include <QStringList>

namespace sins::headless {

/// `monitor --port DEVICE [--baud N] [--duration S] [--record FILE]`: live link statistics and
/// attitude once per second from a serial port or pseudo-terminal; records the byte stream.
int runMonitor(const QStringList& args);

}  // namespace sins::headless
