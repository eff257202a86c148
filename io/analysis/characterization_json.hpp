#pragma once
// The characterisation results as JSON (`characterize --out`, the GUI's "Export noise JSON"):
// static statistics, the six Allan curves with their read-offs (bias instability in both
// conventions: the IEEE B and the Allan floor), the datasheet table and the tuning.
#include <QJsonObject>
#include <QString>

#include "core/analysis/characterization.hpp"

namespace sins::io {

/// Where the samples came from (for the JSON's input fields).
struct CharacterizationInput {
  QString path;  ///< input file, or a description of the live capture
  qint64 rows = 0;
  qint64 bad_rows = 0;
  qint64 first_bad_line = 0;
};

QJsonObject characterizationJson(const analysis::Characterization& c,
                                 const CharacterizationInput& input);

}  // namespace sins::io
