#pragma once
// The main window of SINS Studio: connection bar, live views in docks (layout remembered with
// QSettings), parameters panel and status bar. It holds no estimator: the acquisition/fusion
// worker (on its own thread) calls the public slots through queued signals with value batches,
// and listens to the request signals.
#include <QMainWindow>
#include <QPointer>
#include <QTimer>

#include "ui/model/fusion_frame.hpp"
#include "ui/model/fusion_settings.hpp"
#include "ui/model/link_status.hpp"
#include "ui/model/mag_point_batch.hpp"
#include "ui/panels/connection_request.hpp"

class QComboBox;
class QCheckBox;
class QDockWidget;

namespace sins::ui {

class AttitudeView;
class CalibrationWizard;
class CharacterisationView;
class ConnectionBar;
class GateTimelineView;
class LiveView;
class NavKinematicsView;
class ParametersPanel;
class QuaternionDcmView;
class StatusPanel;
class TrackView;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ConnectionBar* connectionBar() const { return connection_bar_; }
  ParametersPanel* parametersPanel() const { return parameters_; }
  StatusPanel* statusPanel() const { return status_; }
  QuaternionDcmView* quaternionView() const { return quaternion_view_; }
  AttitudeView* attitudeView() const { return attitude_view_; }
  NavKinematicsView* kinematicsView() const { return kinematics_view_; }
  TrackView* trackView() const { return track_view_; }
  GateTimelineView* gateView() const { return gate_view_; }
  QList<QDockWidget*> docks() const { return docks_; }
  CalibrationWizard* calibrationWizard() const;
  CharacterisationView* characterisationView() const;
  QComboBox* timeWindowCombo() const { return time_window_; }
  QCheckBox* pauseBox() const { return pause_; }
  long long framesReceived() const { return frames_received_; }

 public slots:
  /// Fusion output, in time order; a batch whose time goes back starts a new session.
  void onFusionBatch(const sins::ui::FusionBatch& batch);
  void onLinkStatus(const sins::ui::LinkStatus& status);
  void onConnectionState(sins::ui::ConnectionState state, const QString& detail);
  void setScenarios(const QStringList& names);
  /// Opens (or raises) the calibration wizard; the worker connects to calibrationWizard().
  void openCalibrationWizard();
  /// Opens (or raises) the IMU characterisation window; the worker connects to it.
  void openCharacterisation();
  void showAbout();
  /// Back to the default dock layout (the View menu's "Reset layout").
  void resetLayout();

 signals:
  void connectRequested(const sins::ui::ConnectionRequest& request);
  void disconnectRequested();
  void recordRequested(const QString& path);
  void settingsChanged(const sins::ui::FusionSettings& settings);
  void reinitialiseRequested();
  void resetTrackRequested();
  void calibrationWizardOpened(sins::ui::CalibrationWizard* wizard);
  void characterisationOpened(sins::ui::CharacterisationView* view);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  QDockWidget* addView(const QString& title, const QString& object_name, QWidget* view,
                       Qt::DockWidgetArea area);
  void buildMenus();
  void buildPlotToolBar();
  void applyDefaultLayout();
  void clearViews();
  std::vector<LiveView*> liveViews() const;

  ConnectionBar* connection_bar_ = nullptr;
  ParametersPanel* parameters_ = nullptr;
  StatusPanel* status_ = nullptr;
  QuaternionDcmView* quaternion_view_ = nullptr;
  AttitudeView* attitude_view_ = nullptr;
  NavKinematicsView* kinematics_view_ = nullptr;
  TrackView* track_view_ = nullptr;
  GateTimelineView* gate_view_ = nullptr;
  QList<QDockWidget*> docks_;
  QComboBox* time_window_ = nullptr;
  QCheckBox* pause_ = nullptr;
  QPointer<CalibrationWizard> wizard_;
  QPointer<CharacterisationView> characterisation_;
  QByteArray default_state_;
  QTimer rate_timer_;
  QTimer frame_timer_;  ///< the one redraw clock of every view (~30 Hz)
  int last_redraws_ = 0;
  double last_t_s_ = 0.0;
  long long frames_received_ = 0;
};

}  // namespace sins::ui
