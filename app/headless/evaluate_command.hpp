#pragma once
#include <QStringList>

namespace sins::headless {

/// `sins-studio --headless evaluate --track track.csv [--truth truth.csv] [--positions ref.csv]
/// [--summary out.json] [--plot error.svg]`: orientation accuracy of a track against a reference
/// (BROAD's metric); its closure and position RMSE after a 2-D rigid alignment.
int runEvaluate(const QStringList& args);

}  // namespace sins::headless
