#include "app/headless/evaluate_track.hpp"

#include "core/analysis/track_error.hpp"
#include "core/types/samples.hpp"
#include "io/analysis/position_csv_reader.hpp"

namespace sins::headless {
namespace {

QString statusText(analysis::TrackErrorStatus s) {
  return QString::fromUtf8(analysis::trackErrorStatusText(s));
}

QJsonObject closureJson(const analysis::ClosureError& c, const io::PositionCsvRead& track) {
  QJsonObject o;
  o[QStringLiteral("horizontal_m")] = c.horizontal_m;
  o[QStringLiteral("error_3d_m")] = c.error_3d_m;
  o[QStringLiteral("distance_m")] = c.distance_m;
  o[QStringLiteral("horizontal_percent")] = c.horizontal_percent;
  o[QStringLiteral("percent_3d")] = c.percent_3d;
  o[QStringLiteral("t_start_s")] = track.rows.front().t_s;
  o[QStringLiteral("t_end_s")] = track.rows.back().t_s;
  o[QStringLiteral("rows")] = static_cast<double>(track.rows.size());
  o[QStringLiteral("rows_before_dr_start")] = static_cast<double>(track.inactive_rows);
  o[QStringLiteral("bad_rows")] = static_cast<double>(track.bad_rows);
  return o;
}

QJsonObject rmseJson(const analysis::TrackRmse& r, const io::PositionCsvRead& ref) {
  QJsonObject o;
  o[QStringLiteral("horizontal_rmse_m")] = r.horizontal_rmse_m;
  o[QStringLiteral("horizontal_max_m")] = r.horizontal_max_m;
  if (ref.has_height)
    o[QStringLiteral("vertical_rmse_m")] = r.vertical_rmse_m;
  o[QStringLiteral("pairs")] = static_cast<double>(r.pairs);
  o[QStringLiteral("alignment_rotation_deg")] = r.alignment.rotation_rad * kRadToDeg;
  o[QStringLiteral("alignment_translation_m")] =
      QJsonObject{{QStringLiteral("x"), r.alignment.translation_m.x()},
                  {QStringLiteral("y"), r.alignment.translation_m.y()}};
  o[QStringLiteral("reference_rows")] = static_cast<double>(ref.rows.size());
  o[QStringLiteral("reference_bad_rows")] = static_cast<double>(ref.bad_rows);
  return o;
}

}  // namespace

TrackPositionEvaluation evaluateTrackPositions(const QString& track_path,
                                               const QString& reference_path) {
  TrackPositionEvaluation e;
  const io::PositionCsvRead track = io::readPositionCsv(track_path.toStdString());
  if (!track.ok) {
    e.error = QString::fromStdString(track.error);
    return e;
  }
  const analysis::ClosureError c = analysis::closureError(track.rows);
  if (c.status != analysis::TrackErrorStatus::kOk) {
    e.error = QStringLiteral("%1: closure: %2").arg(track_path, statusText(c.status));
    return e;
  }
  e.json[QStringLiteral("closure")] = closureJson(c, track);
  e.text = QStringLiteral(
               "  closure (end - start) horizontal %1 m (%2 % of %3 m), 3-D %4 m over "
               "%5-%6 s\n")
               .arg(c.horizontal_m, 0, 'f', 3)
               .arg(c.horizontal_percent, 0, 'f', 2)
               .arg(c.distance_m, 0, 'f', 2)
               .arg(c.error_3d_m, 0, 'f', 3)
               .arg(track.rows.front().t_s, 0, 'f', 2)
               .arg(track.rows.back().t_s, 0, 'f', 2);
  if (!reference_path.isEmpty()) {
    const io::PositionCsvRead ref = io::readPositionCsv(reference_path.toStdString());
    if (!ref.ok) {
      e.error = QString::fromStdString(ref.error);
      return e;
    }
    const analysis::TrackRmse r = analysis::trackRmse(track.rows, ref.rows);
    if (r.status != analysis::TrackErrorStatus::kOk) {
      e.error =
          QStringLiteral("%1 against %2: %3").arg(track_path, reference_path, statusText(r.status));
      return e;
    }
    e.json[QStringLiteral("reference")] = rmseJson(r, ref);
    e.text += QStringLiteral(
                  "  against the reference positions (2-D rigid alignment: %1 deg, %2 pairs): "
                  "horizontal RMSE %3 m, max %4 m")
                  .arg(r.alignment.rotation_rad * kRadToDeg, 0, 'f', 2)
                  .arg(r.pairs)
                  .arg(r.horizontal_rmse_m, 0, 'f', 3)
                  .arg(r.horizontal_max_m, 0, 'f', 3);
    if (ref.has_height)
      e.text += QStringLiteral(", vertical RMSE %1 m").arg(r.vertical_rmse_m, 0, 'f', 3);
    e.text += QStringLiteral("\n");
  }
  e.ok = true;
  return e;
}

}  // namespace sins::headless
