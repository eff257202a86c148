#pragma once
#include <QStringList>

namespace sins::headless {

/// `sins-studio --headless evaluate --track track.csv --truth truth.csv [--summary out.json]
/// [--plot error.svg]`: orientation accuracy of a track against a reference (BROAD's metric).
int runEvaluate(const QStringList& args);

}  // namespace sins::headless
