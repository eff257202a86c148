#include "ui/calib/capture_page.hpp"

#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

#include "ui/gl/point_cloud_view.hpp"

namespace sins::ui {

CapturePage::CapturePage(QWidget* parent) : QWizardPage(parent) {
  setTitle(tr("3. Rotate the board through every orientation"));
  setSubTitle(tr("Turn it slowly; follow the orange arrow until the sphere is green all over."));
  cloud_ = new PointCloudView(this);
  cloud_->setObjectName(QStringLiteral("captureCloud"));

  start_ = new QPushButton(tr("Start capture"), this);
  start_->setObjectName(QStringLiteral("startCapture"));
  stop_ = new QPushButton(tr("Stop"), this);
  stop_->setObjectName(QStringLiteral("stopCapture"));
  stop_->setEnabled(false);
  colour_ = new QComboBox(this);
  colour_->addItem(tr("Colour by coverage cell"));
  colour_->addItem(tr("Colour by time"));
  connect(colour_, &QComboBox::currentIndexChanged, this, [this](int i) {
    cloud_->setColourMode(i == 0 ? PointCloudView::ColourMode::kCell
                                 : PointCloudView::ColourMode::kTime);
  });

  cue_ = new QLabel(tr("Press 'Start capture', then turn the board."), this);
  cue_->setObjectName(QStringLiteral("cue"));
  cue_->setWordWrap(true);
  QFont big = cue_->font();
  big.setPointSizeF(big.pointSizeF() * 1.35);
  big.setBold(true);
  cue_->setFont(big);
  cue_->setStyleSheet(QStringLiteral("color:#e65100"));
  coverage_ = new QProgressBar(this);
  coverage_->setRange(0, 100);
  coverage_->setFormat(tr("coverage %p %"));
  points_ = new QLabel(tr("0 points"), this);
  disturbance_ = new QLabel(this);
  disturbance_->setWordWrap(true);
  disturbance_->setStyleSheet(
      QStringLiteral("background:#ffebee;color:#b71c1c;padding:4px;border-radius:3px"));
  disturbance_->setVisible(false);
  fit_ = new QLabel(tr("Fit: waiting for enough points."), this);
  fit_->setWordWrap(true);
  fit_->setTextFormat(Qt::RichText);
  state_ = new QLabel(this);
  state_->setWordWrap(true);

  auto* side = new QVBoxLayout;
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(stop_);
  side->addLayout(buttons);
  side->addWidget(colour_);
  side->addSpacing(8);
  side->addWidget(cue_);
  side->addSpacing(8);
  side->addWidget(coverage_);
  side->addWidget(points_);
  side->addWidget(disturbance_);
  auto* fit_box = new QGroupBox(tr("Live fit"), this);
  auto* fit_layout = new QVBoxLayout(fit_box);
  fit_layout->addWidget(fit_);
  side->addWidget(fit_box);
  side->addWidget(state_);
  side->addStretch(1);
  auto* side_widget = new QWidget(this);
  side_widget->setLayout(side);
  side_widget->setFixedWidth(300);

  auto* layout = new QHBoxLayout(this);
  layout->addWidget(cloud_, 1);
  layout->addWidget(side_widget);

  connect(start_, &QPushButton::clicked, this, [this] {
    reset();
    start_->setEnabled(false);
    stop_->setEnabled(true);
    state_->setText(tr("Capturing…"));
    emit startRequested();
  });
  connect(stop_, &QPushButton::clicked, this, [this] {
    stop_->setEnabled(false);
    emit stopRequested();
  });
}

void CapturePage::reset() {
  cloud_->clearPoints();
  cloud_->setCoverage(CoverageState{});
  cloud_->setEllipsoid(EllipsoidFit{});
  coverage_->setValue(0);
  points_->setText(tr("0 points"));
  disturbance_->setVisible(false);
  fit_->setText(tr("Fit: waiting for enough points."));
  finished_ = false;
  emit completeChanged();
}

void CapturePage::appendPoints(const MagPointBatch& batch) {
  cloud_->appendPoints(batch);
}

void CapturePage::setCoverage(const CoverageState& c) {
  cloud_->setCoverage(c);
  coverage_->setValue(static_cast<int>(std::lround(100.0 * c.coverage_fraction)));
  points_->setText(tr("%1 points accepted, %2 shown").arg(c.point_count).arg(cloud_->pointCount()));
  if (!c.next_sentence.empty())
    cue_->setText(QString::fromStdString(c.next_sentence));
  disturbance_->setVisible(c.disturbance);
  if (c.disturbance)
    disturbance_->setText(
        tr("⚠ The field magnitude jumped (a magnet, steel or a motor nearby?). "
           "Those points are excluded; move away from the disturbance."));
}

void CapturePage::setLiveFit(const EllipsoidFit& fit, const QStringList& lines) {
  cloud_->setEllipsoid(fit);
  fit_->setText(lines.join(QStringLiteral("<br>")));
}

void CapturePage::setFinished(const QString& why) {
  finished_ = true;
  start_->setEnabled(true);
  start_->setText(tr("Capture again"));
  stop_->setEnabled(false);
  state_->setText(why);
  cloud_->fitView();
  emit completeChanged();
}

QString CapturePage::cueText() const {
  return cue_->text();
}

int CapturePage::coveragePercent() const {
  return coverage_->value();
}

}  // namespace sins::ui
