#pragma once
// The fusion parameters: AHRS mode and frame, gate tolerances, ZUPT detector and thresholds,
// profile load/save, "re-initialise here" and "reset track". Every change emits the whole
// FusionSettings value; the worker applies it live.
#include <QWidget>

#include "ui/model/fusion_settings.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace sins::ui {

class ParametersPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ParametersPanel(QWidget* parent = nullptr);

  FusionSettings settings() const;
  void setSettings(const FusionSettings& settings);  ///< emits settingsChanged once

  bool saveProfile(const QString& path, QString* error) const;
  /// What "Save profile" does after its file dialog: save, status line, error dialog on failure.
  bool saveProfileTo(const QString& path);
  bool loadProfile(const QString& path, QString* error);

  QComboBox* ahrsModeCombo() const { return ahrs_mode_; }
  QComboBox* frameCombo() const { return frame_; }
  QDoubleSpinBox* accGateSpin() const { return acc_gate_; }
  QComboBox* zuptDetectorCombo() const { return zupt_detector_; }

 signals:
  void settingsChanged(const sins::ui::FusionSettings& settings);
  /// New navigation frame from the current static period.
  void reinitialiseRequested();
  /// Position and velocity back to zero; attitude kept.
  void resetTrackRequested();

 private:
  void emitChanged();
  QDoubleSpinBox* spin(double lo, double hi, double step, int decimals, const QString& suffix,
                       const QString& tip);

  QComboBox* ahrs_mode_ = nullptr;
  QComboBox* frame_ = nullptr;
  QDoubleSpinBox* acc_gate_ = nullptr;
  QDoubleSpinBox* mag_gate_ = nullptr;
  QDoubleSpinBox* dip_gate_ = nullptr;
  QCheckBox* zupt_enabled_ = nullptr;
  QComboBox* zupt_detector_ = nullptr;
  QDoubleSpinBox* zupt_acc_ = nullptr;
  QDoubleSpinBox* zupt_gyro_ = nullptr;
  QDoubleSpinBox* zupt_duration_ = nullptr;
  QCheckBox* baseline_ = nullptr;
  QLabel* profile_status_ = nullptr;
  bool updating_ = false;
};

}  // namespace sins::ui
