#include "widgets/live_view.hpp"

#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QVBoxLayout>
#include <cmath>

#include "plot/plot_panel.hpp"

namespace hydrocast::ui {

namespace {
struct ChannelInfo {
  Channel ch;
  int panel;
  double scale;  // SI -> display
  int decimals;
};
constexpr ChannelInfo kChannels[kChannelCount] = {{Channel::pn, 0, 1e-6, 2},
                                                  {Channel::pr, 0, 1e-6, 2},
                                                  {Channel::qs, 1, 6e4, 2},
                                                  {Channel::temp, 2, 1.0, 1},
                                                  {Channel::x, 3, 1e3, 1}};

double nice_ceil(double v) {
  if (v <= 0) return 1.0;
  const double e = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * e >= v) return m * e;
  return 10 * e;
}
}  // namespace

QColor LiveView::channelColor(Channel c) {
  switch (c) {
    case Channel::pn:
      return QColor(0xd6, 0x27, 0x28);
    case Channel::pr:
      return QColor(0xff, 0x7f, 0x0e);
    case Channel::qs:
      return QColor(0x1f, 0x77, 0xb4);
    case Channel::temp:
      return QColor(0x2c, 0xa0, 0x2c);
    case Channel::x:
      return QColor(0x94, 0x67, 0xbd);
  }
  return Qt::black;
}

LiveView::LiveView(QWidget* parent) : QWidget(parent), ring_(60000) {
  auto* plots = new QVBoxLayout();
  plots->setSpacing(2);
  const QString titles[4] = {tr("MPa"), tr("L/min"), tr("\u00b0C"), tr("mm")};
  for (const QString& t : titles) {
    auto* p = new PlotPanel(t, this);
    panels_.push_back(p);
    plots->addWidget(p, 1);
    p->canvas()->installEventFilter(this);
  }
  panels_[0]->addSeries(tr("pn cap-side pressure"), channelColor(Channel::pn));
  panels_[0]->addSeries(tr("pr rod-side pressure"), channelColor(Channel::pr));
  panels_[1]->addSeries(tr("Qs inlet flow"), channelColor(Channel::qs));
  panels_[2]->addSeries(tr("T oil temperature"), channelColor(Channel::temp));
  panels_[3]->addSeries(tr("x displacement"), channelColor(Channel::x));
  panels_[0]->setYRange(0, 5);
  panels_[1]->setYRange(0, 8);
  panels_[2]->setYRange(20, 30);
  panels_[3]->setYRange(0, 260);

  auto* box = new QGroupBox(tr("Readings"), this);
  auto* grid = new QGridLayout(box);
  const QString names[kChannelCount] = {tr("Cap-side pressure pn"), tr("Rod-side pressure pr"),
                                        tr("Inlet flow Qs"), tr("Oil temperature T"), tr("Displacement x")};
  QFont big = font();
  big.setPointSizeF(font().pointSizeF() * 1.6);
  big.setBold(true);
  for (int i = 0; i < kChannelCount; ++i) {
    auto* n = new QLabel(names[i], box);
    n->setStyleSheet(QStringLiteral("color: %1;").arg(channelColor(static_cast<Channel>(i)).name()));
    readouts_[static_cast<size_t>(i)] = new QLabel(QStringLiteral("\u2013"), box);
    readouts_[static_cast<size_t>(i)]->setFont(big);
    readouts_[static_cast<size_t>(i)]->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    readouts_[static_cast<size_t>(i)]->setMinimumWidth(150);
    grid->addWidget(n, 2 * i, 0);
    grid->addWidget(readouts_[static_cast<size_t>(i)], 2 * i + 1, 0);
  }
  grid->setRowStretch(2 * kChannelCount, 1);
  auto* lay = new QHBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  lay->addLayout(plots, 1);
  lay->addWidget(box, 0);

  timer_.setInterval(25);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &LiveView::redraw);
  timer_.start();
}

LiveView::~LiveView() = default;

void LiveView::setSource(SampleSource* source) {
  if (src_) disconnect(src_, nullptr, this, nullptr);
  src_ = source;
  clear();
  if (src_) connect(src_, &SampleSource::samplesReady, this, &LiveView::onSamples);
}

void LiveView::clear() {
  ring_.clear();
  dirty_ = true;
}

void LiveView::onSamples(const SampleBatch& batch) {
  ring_.push(std::span<const Sample>(batch.constData(), static_cast<size_t>(batch.size())));
  dirty_ = true;
}

bool LiveView::eventFilter(QObject* o, QEvent* e) {
  if (e->type() == QEvent::Paint && !panels_.empty() && o == panels_[0]->canvas()) ++repaints_;
  return QWidget::eventFilter(o, e);
}

void LiveView::redraw() {
  if (!dirty_ || ring_.size() == 0) return;
  dirty_ = false;
  ++redraws_;
  const double t1 = ring_.back().t;
  const double t0 = t1 - window_s_;
  double lo[4] = {1e300, 1e300, 1e300, 1e300}, hi[4] = {-1e300, -1e300, -1e300, -1e300};
  int series_in_panel[4] = {0, 0, 0, 0};
  for (const ChannelInfo& ci : kChannels) {
    PlotPanel* p = panels_[static_cast<size_t>(ci.panel)];
    const int buckets = std::max(50, p->plotArea().width());
    ring_.decimate(ci.ch, t0, t1, buckets, ci.scale, scratch_);
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(scratch_.size()));
    for (const PlotPoint& q : scratch_) {
      pts.append(QPointF(q.x, q.y));
      lo[ci.panel] = std::min(lo[ci.panel], q.y);
      hi[ci.panel] = std::max(hi[ci.panel], q.y);
    }
    p->setPoints(series_in_panel[ci.panel]++, pts);
    const double v = ring_.back().measured[ci.ch];
    readouts_[static_cast<size_t>(ci.ch)]->setText(std::isfinite(v)
                                                       ? QStringLiteral("%1 %2")
                                                             .arg(v * ci.scale, 0, 'f', ci.decimals)
                                                             .arg(ci.ch == Channel::qs     ? tr("L/min")
                                                                  : ci.ch == Channel::temp ? tr("\u00b0C")
                                                                  : ci.ch == Channel::x    ? tr("mm")
                                                                                           : tr("MPa"))
                                                       : tr("missing"));
  }
  for (PlotPanel* p : panels_) p->setXRange(std::max(0.0, t0), std::max(t1, window_s_));
  // value ranges: pressures and flow from zero, temperature around the data; grow at once, shrink slowly
  for (int i = 0; i < 3; ++i) {
    if (lo[i] > hi[i]) continue;
    PlotPanel* p = panels_[static_cast<size_t>(i)];
    if (i < 2) {
      const double want = nice_ceil(std::max(hi[i] * 1.15, 1.0));
      if (want > p->yMax() || want < 0.5 * p->yMax()) p->setYRange(0, want);
    } else {
      const double a = std::floor(lo[i] - 1.0), b = std::ceil(hi[i] + 1.0);
      if (lo[i] < p->yMin() || hi[i] > p->yMax() || (p->yMax() - p->yMin()) > 4 * (b - a)) p->setYRange(a, b);
    }
  }
}

}  // namespace hydrocast::ui
