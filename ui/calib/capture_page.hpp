#pragma once
// Wizard step 3: rotation capture. The live point cloud with the coverage sphere and the
// "point here next" arrow, the cue as a sentence, coverage and point count, live fit metrics,
// and a warning while a field disturbance is excluding points. The engine decides when to stop
// (captureFinished) or the user presses Stop.
#include <QWizardPage>

#include "ui/model/mag_point_batch.hpp"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace sins::ui {

class PointCloudView;

class CapturePage : public QWizardPage {
  Q_OBJECT
 public:
  explicit CapturePage(QWidget* parent = nullptr);
  bool isComplete() const override { return finished_; }

  void appendPoints(const MagPointBatch& batch);
  void setCoverage(const CoverageState& coverage);
  /// Live metrics once enough points exist; `lines` are "name: value" in words.
  void setLiveFit(const EllipsoidFit& fit, const QStringList& lines);
  /// The engine stopped the capture (thresholds met) or acknowledged Stop.
  void setFinished(const QString& why);
  void reset();

  PointCloudView* cloud() const { return cloud_; }
  QString cueText() const;
  int coveragePercent() const;

 signals:
  void startRequested();
  void stopRequested();

 private:
  PointCloudView* cloud_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* stop_ = nullptr;
  QComboBox* colour_ = nullptr;
  QProgressBar* coverage_ = nullptr;
  QLabel* points_ = nullptr;
  QLabel* cue_ = nullptr;
  QLabel* disturbance_ = nullptr;
  QLabel* fit_ = nullptr;
  QLabel* state_ = nullptr;
  bool finished_ = false;
};

}  // namespace sins::ui
