#include "ui/main_window.hpp"

#include <QAction>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "sins/version.hpp"
#include "ui/calib/calibration_wizard.hpp"
#include "ui/gl/attitude_gl_view.hpp"
#include "ui/panels/about_dialog.hpp"
#include "ui/panels/connection_bar.hpp"
#include "ui/panels/parameters_panel.hpp"
#include "ui/panels/status_panel.hpp"
#include "ui/plot/time_series_plot.hpp"
#include "ui/views/attitude_view.hpp"
#include "ui/views/characterisation_view.hpp"
#include "ui/views/gate_timeline_view.hpp"
#include "ui/views/nav_kinematics_view.hpp"
#include "ui/views/quaternion_dcm_view.hpp"
#include "ui/views/track_view.hpp"

namespace sins::ui {
namespace {

void registerMetaTypes() {
  qRegisterMetaType<FusionBatch>("sins::ui::FusionBatch");
  qRegisterMetaType<LinkStatus>("sins::ui::LinkStatus");
  qRegisterMetaType<FusionSettings>("sins::ui::FusionSettings");
  qRegisterMetaType<ConnectionRequest>("sins::ui::ConnectionRequest");
  qRegisterMetaType<ConnectionState>("sins::ui::ConnectionState");
  qRegisterMetaType<MagPointBatch>("sins::ui::MagPointBatch");
  qRegisterMetaType<CoverageState>("sins::ui::CoverageState");
  qRegisterMetaType<CalibrationResultCard>("sins::ui::CalibrationResultCard");
  qRegisterMetaType<StillnessResult>("sins::ui::StillnessResult");
}

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");
constexpr int kLayoutVersion = 1;

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  registerMetaTypes();
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(QStringLiteral("%1 %2 — live monitoring")
                     .arg(QString::fromUtf8(kAppName), QString::fromUtf8(kVersion)));
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                 QMainWindow::AllowTabbedDocks);

  // Connection bar as the first tool bar.
  connection_bar_ = new ConnectionBar(this);
  auto* connection_tools = addToolBar(tr("Connection"));
  connection_tools->setObjectName(QStringLiteral("connectionToolBar"));
  connection_tools->setMovable(false);
  connection_tools->addWidget(connection_bar_);
  connect(connection_bar_, &ConnectionBar::connectRequested, this,
          [this](const ConnectionRequest& r) {
            clearViews();
            emit connectRequested(r);
          });
  connect(connection_bar_, &ConnectionBar::disconnectRequested, this,
          &MainWindow::disconnectRequested);
  connect(connection_bar_, &ConnectionBar::recordRequested, this, &MainWindow::recordRequested);
  addToolBarBreak();
  buildPlotToolBar();

  // Views.
  quaternion_view_ = new QuaternionDcmView(this);
  attitude_view_ = new AttitudeView(this);
  kinematics_view_ = new NavKinematicsView(this);
  track_view_ = new TrackView(this);
  gate_view_ = new GateTimelineView(this);
  parameters_ = new ParametersPanel(this);
  connect(parameters_, &ParametersPanel::settingsChanged, this, &MainWindow::settingsChanged);
  connect(parameters_, &ParametersPanel::settingsChanged, this, [this](const FusionSettings& s) {
    attitude_view_->glView()->setNedFrame(s.nav_frame == NavFrameChoice::kNed);
  });
  connect(parameters_, &ParametersPanel::reinitialiseRequested, this,
          &MainWindow::reinitialiseRequested);
  connect(parameters_, &ParametersPanel::resetTrackRequested, this, [this] {
    track_view_->clear();
    emit resetTrackRequested();
  });

  auto* placeholder = new QWidget(this);
  placeholder->setMaximumSize(0, 0);
  setCentralWidget(placeholder);  // every view is a dock; the centre stays empty
  addView(tr("Parameters"), QStringLiteral("dockParameters"), parameters_, Qt::LeftDockWidgetArea);
  addView(tr("Quaternion and DCM (Fig. 14)"), QStringLiteral("dockQuaternion"), quaternion_view_,
          Qt::RightDockWidgetArea);
  addView(tr("Attitude"), QStringLiteral("dockAttitude"), attitude_view_, Qt::RightDockWidgetArea);
  addView(tr("Navigation-frame acceleration and velocity (Figs. 8-11)"),
          QStringLiteral("dockKinematics"), kinematics_view_, Qt::RightDockWidgetArea);
  addView(tr("Dead-reckoning track (Fig. 15)"), QStringLiteral("dockTrack"), track_view_,
          Qt::RightDockWidgetArea);
  addView(tr("Gate timeline"), QStringLiteral("dockGates"), gate_view_, Qt::RightDockWidgetArea);
  applyDefaultLayout();
  default_state_ = saveState(kLayoutVersion);

  status_ = new StatusPanel(this);
  statusBar()->addPermanentWidget(status_);
  statusBar()->showMessage(tr("Ready: choose a source and press Connect."));
  buildMenus();

  resize(1560, 960);
  QSettings settings;
  if (settings.contains(kGeometryKey))
    restoreGeometry(settings.value(kGeometryKey).toByteArray());
  if (settings.contains(kStateKey))
    restoreState(settings.value(kStateKey).toByteArray(), kLayoutVersion);

  // One redraw clock for every view: all plots repaint in the same event-loop turn, so the
  // window (composed through OpenGL, since it holds QOpenGLWidgets) is flushed once per frame.
  for (LiveView* v : liveViews())
    v->useExternalClock();
  frame_timer_.setInterval(33);
  frame_timer_.setTimerType(Qt::PreciseTimer);
  connect(&frame_timer_, &QTimer::timeout, this, [this] {
    if (isMinimized())
      return;
    for (LiveView* v : liveViews())
      v->tick();
  });
  frame_timer_.start();

  rate_timer_.setInterval(1000);
  connect(&rate_timer_, &QTimer::timeout, this, [this] {
    const int redraws = quaternion_view_->quaternionPlot()->redrawCount();
    status_->setUiRate(redraws - last_redraws_);
    last_redraws_ = redraws;
  });
  rate_timer_.start();
}

MainWindow::~MainWindow() {
  if (wizard_)
    delete wizard_.data();
  delete characterisation_.data();
}

QDockWidget* MainWindow::addView(const QString& title, const QString& object_name, QWidget* view,
                                 Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(object_name);
  dock->setWidget(view);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
  addDockWidget(area, dock);
  docks_.append(dock);
  return dock;
}

void MainWindow::applyDefaultLayout() {
  QDockWidget* params = findChild<QDockWidget*>(QStringLiteral("dockParameters"));
  QDockWidget* quaternion = findChild<QDockWidget*>(QStringLiteral("dockQuaternion"));
  QDockWidget* attitude = findChild<QDockWidget*>(QStringLiteral("dockAttitude"));
  QDockWidget* kinematics = findChild<QDockWidget*>(QStringLiteral("dockKinematics"));
  QDockWidget* track = findChild<QDockWidget*>(QStringLiteral("dockTrack"));
  QDockWidget* gates = findChild<QDockWidget*>(QStringLiteral("dockGates"));
  for (QDockWidget* d : docks_) {
    d->setFloating(false);
    d->show();
  }
  addDockWidget(Qt::LeftDockWidgetArea, params);
  addDockWidget(Qt::RightDockWidgetArea, quaternion);
  splitDockWidget(quaternion, kinematics, Qt::Vertical);
  splitDockWidget(quaternion, attitude, Qt::Horizontal);
  splitDockWidget(kinematics, track, Qt::Horizontal);
  tabifyDockWidget(track, gates);
  track->raise();
  resizeDocks({params}, {300}, Qt::Horizontal);
  resizeDocks({quaternion, attitude}, {760, 500}, Qt::Horizontal);
  resizeDocks({quaternion, kinematics}, {400, 480}, Qt::Vertical);
}

void MainWindow::buildPlotToolBar() {
  auto* tools = addToolBar(tr("Plots"));
  tools->setObjectName(QStringLiteral("plotToolBar"));
  tools->setMovable(false);
  auto* caption = new QLabel(tr("  Time window "), tools);
  caption->setStyleSheet(QStringLiteral("color:#555"));
  tools->addWidget(caption);
  time_window_ = new QComboBox(tools);
  time_window_->setObjectName(QStringLiteral("timeWindow"));
  time_window_->addItem(tr("last 10 s"), 10.0);
  time_window_->addItem(tr("last 60 s"), 60.0);
  time_window_->addItem(tr("whole session"), 0.0);
  tools->addWidget(time_window_);
  pause_ = new QCheckBox(tr("Pause plotting"), tools);
  pause_->setObjectName(QStringLiteral("pausePlotting"));
  pause_->setToolTip(tr("Freeze the plots; acquisition and fusion keep running"));
  tools->addSeparator();
  tools->addWidget(pause_);
  auto* hint = new QLabel(tr("    Right-click a plot to export it as PNG, SVG or CSV."), tools);
  hint->setStyleSheet(QStringLiteral("color:#777"));
  tools->addWidget(hint);
  connect(time_window_, &QComboBox::currentIndexChanged, this, [this] {
    const double seconds = time_window_->currentData().toDouble();
    for (LiveView* v : liveViews())
      if (v != track_view_)  // the track view keeps the whole walk
        v->setTimeWindow(seconds);
  });
  connect(pause_, &QCheckBox::toggled, this, [this](bool paused) {
    for (LiveView* v : liveViews())
      v->setPaused(paused);
  });
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : docks_)
    view->addAction(d->toggleViewAction());
  view->addSeparator();
  view->addAction(tr("Reset layout"), this, &MainWindow::resetLayout);
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("Magnetometer &calibration wizard…"), this,
                   &MainWindow::openCalibrationWizard);
  tools->addAction(tr("IMU c&haracterisation (Allan deviation)…"), this,
                   &MainWindow::openCharacterisation);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About SINS Studio"), this, &MainWindow::showAbout);
}

std::vector<LiveView*> MainWindow::liveViews() const {
  return {quaternion_view_, attitude_view_, kinematics_view_, track_view_, gate_view_};
}

void MainWindow::clearViews() {
  for (LiveView* v : liveViews())
    v->clear();
  last_t_s_ = 0.0;
  frames_received_ = 0;
}

void MainWindow::onFusionBatch(const FusionBatch& batch) {
  if (batch.empty())
    return;
  if (frames_received_ > 0 && batch.front().t_s < last_t_s_)
    clearViews();  // time went back: a new session (replay restarted, device reset)
  for (LiveView* v : liveViews())
    v->appendBatch(batch);
  last_t_s_ = batch.back().t_s;
  frames_received_ += static_cast<long long>(batch.size());
}

void MainWindow::onLinkStatus(const LinkStatus& status) {
  status_->setLinkStatus(status);
  if (!status.detail.isEmpty())
    statusBar()->showMessage(status.detail, 3000);
}

void MainWindow::onConnectionState(ConnectionState state, const QString& detail) {
  connection_bar_->setConnectionState(state, detail);
  statusBar()->showMessage(
      detail.isEmpty()
          ? QString::fromUtf8(connectionStateText(state))
          : QStringLiteral("%1: %2").arg(QString::fromUtf8(connectionStateText(state)), detail));
}

void MainWindow::setScenarios(const QStringList& names) {
  connection_bar_->setScenarios(names);
}

void MainWindow::openCalibrationWizard() {
  if (!wizard_) {
    wizard_ = new CalibrationWizard(nullptr);
    wizard_->setAttribute(Qt::WA_DeleteOnClose, false);
    emit calibrationWizardOpened(wizard_);
  }
  wizard_->show();
  wizard_->raise();
}

void MainWindow::openCharacterisation() {
  if (!characterisation_) {
    characterisation_ = new CharacterisationView(nullptr);  // its own window, like the wizard
    emit characterisationOpened(characterisation_);
  }
  characterisation_->show();
  characterisation_->raise();
}

CharacterisationView* MainWindow::characterisationView() const {
  return characterisation_.data();
}

void MainWindow::resetLayout() {
  restoreState(default_state_, kLayoutVersion);
}

void MainWindow::showAbout() {
  showAboutDialog(this);
}

CalibrationWizard* MainWindow::calibrationWizard() const {
  return wizard_.data();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kLayoutVersion));
  if (wizard_)
    wizard_->close();
  if (characterisation_)
    characterisation_->close();
  QMainWindow::closeEvent(event);
}

}  // namespace sins::ui
