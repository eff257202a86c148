#pragma once
#include <QStringList>

namespace sins::headless {

/// `characterize --input FILE --out noise.json [--plot allan.svg] [--tuning noise.tuning]`:
/// static noise analysis, Allan deviation and tuning of a static capture (project CSV).
int runCharacterize(const QStringList& args);

}  // namespace sins::headless
