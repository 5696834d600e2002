// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/live_view.hpp"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollBar>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "plot/plot_panel.hpp"
#include "predict/latency.hpp"
#include "settings/theme.hpp"

namespace hydrocast::ui {

namespace {
struct ChannelInfo {
  Channel ch;
  int panel;  // units, scale and decimals: Units (settings/units.hpp)
};
constexpr ChannelInfo kChannels[kChannelCount] = {
    {Channel::pn, 0}, {Channel::pr, 0}, {Channel::qs, 1}, {Channel::temp, 2}, {Channel::x, 3}};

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

namespace {
constexpr std::size_t kRingSamples = 600000;  // 10 minutes at 1 kHz
constexpr double kScrollUnit = 0.01;          // the scroll bar counts in 10 ms
}  // namespace

LiveView::LiveView(QWidget* parent) : QWidget(parent), ring_(kRingSamples), pred_ring_(kRingSamples) {
  auto* plots = new QVBoxLayout();
  plots->setSpacing(2);
  const QString titles[4] = {units_.axisTitle(Quantity::pressure), units_.axisTitle(Quantity::flow),
                             units_.axisTitle(Quantity::temperature),
                             units_.axisTitle(Quantity::displacement)};
  for (const QString& t : titles) {
    auto* p = new PlotPanel(t, this);
    panels_.push_back(p);
    plots->addWidget(p, 1);
    p->canvas()->installEventFilter(this);
    p->setMouseTracking(true);
    p->setFocusPolicy(Qt::ClickFocus);
  }
  setFocusPolicy(Qt::StrongFocus);
  panels_[0]->addSeries(tr("pn cap-side pressure"), channelColor(Channel::pn));
  panels_[0]->addSeries(tr("pr rod-side pressure"), channelColor(Channel::pr));
  panels_[1]->addSeries(tr("Qs inlet flow"), channelColor(Channel::qs));
  panels_[2]->addSeries(tr("T oil temperature"), channelColor(Channel::temp));
  panels_[3]->addSeries(tr("x displacement"), channelColor(Channel::x));
  panels_[3]->addSeries(tr("x predicted one horizon ahead"), QColor(0xe3, 0x77, 0xc2));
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
  // the model: envelope of its training data, and the "close now" indicator
  envelope_ = new QLabel(tr("No model loaded"), box);
  envelope_->setWordWrap(true);
  envelope_->setObjectName(QStringLiteral("envelope-label"));
  grid->addWidget(envelope_, 2 * kChannelCount, 0);
  auto* trow = new QHBoxLayout();
  target_on_ = new QCheckBox(tr("Target"), box);
  target_box_ = new QDoubleSpinBox(box);
  target_box_->setRange(0, 1000);
  target_box_->setDecimals(1);
  target_box_->setValue(150);
  target_box_->setSuffix(tr(" mm"));
  trow->addWidget(target_on_);
  trow->addWidget(target_box_, 1);
  grid->addLayout(trow, 2 * kChannelCount + 1, 0);
  close_label_ = new QLabel(QStringLiteral("\u2013"), box);
  close_label_->setObjectName(QStringLiteral("close-now-label"));
  close_label_->setAlignment(Qt::AlignCenter);
  close_label_->setMinimumHeight(big.pointSizeF() * 2.2);
  close_label_->setFont(big);
  grid->addWidget(close_label_, 2 * kChannelCount + 2, 0);
  // the closing law: the model's horizon, or the stopping-delay map of `position`
  auto* drow = new QHBoxLayout();
  delay_label_ = new QLabel(QStringLiteral("\u2013"), box);
  delay_label_->setObjectName(QStringLiteral("delay-label"));
  delay_label_->setWordWrap(true);
  auto* load_map = new QPushButton(tr("Delay map…"), box);
  load_map->setToolTip(
      tr("Load the stopping-delay map of hydrocast-cli position --json: the indicator then scales the "
         "model's predicted travel to the delay of the present pressure, flow and temperature"));
  delay_clear_ = new QPushButton(tr("Clear"), box);
  delay_clear_->setToolTip(tr("Close at the model's own horizon again"));
  delay_clear_->setEnabled(false);
  drow->addWidget(delay_label_, 1);
  drow->addWidget(load_map);
  drow->addWidget(delay_clear_);
  grid->addLayout(drow, 2 * kChannelCount + 3, 0);
  connect(load_map, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Stopping-delay map"), delay_map_path_,
                                                   tr("Positioning results (*.json)"));
    if (f.isEmpty()) return;
    const QString err = loadDelayMap(f);
    if (!err.isEmpty()) QMessageBox::warning(this, tr("Stopping-delay map"), err);
  });
  connect(delay_clear_, &QPushButton::clicked, this, [this] {
    setDelayMap(std::nullopt);
    emit delayMapChanged({});
  });
  const auto apply_target = [this] {
    setTarget(target_on_->isChecked() ? std::optional<double>(target_box_->value() * 1e-3) : std::nullopt);
  };
  connect(target_on_, &QCheckBox::toggled, this, apply_target);
  connect(target_box_, &QDoubleSpinBox::valueChanged, this, apply_target);
  grid->setRowStretch(2 * kChannelCount + 4, 1);
  // exploring: the scroll bar over the ring's 10 minutes, the crosshair's read-out, pause and mark
  scroll_ = new QScrollBar(Qt::Horizontal, this);
  scroll_->setObjectName(QStringLiteral("live-scroll"));
  scroll_->setToolTip(tr("Scroll back over the last 10 minutes (the view pauses; End or Space: live again)"));
  auto* crow = new QHBoxLayout();
  pause_label_ = new QLabel(this);
  pause_label_->setObjectName(QStringLiteral("pause-label"));
  crow->addWidget(pause_label_);
  crow->addWidget(scroll_, 1);
  plots->addLayout(crow);
  // the crosshair's read-out, one line per channel, under the readings
  cursor_label_ = new QLabel(box);
  cursor_label_->setObjectName(QStringLiteral("crosshair-label"));
  cursor_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  grid->addWidget(cursor_label_, 2 * kChannelCount + 4, 0);
  grid->setRowStretch(2 * kChannelCount + 4, 0);
  grid->setRowStretch(2 * kChannelCount + 5, 1);
  pause_action_ = new QAction(tr("Pause live view"), this);
  pause_action_->setCheckable(true);
  pause_action_->setShortcut(QKeySequence(Qt::Key_Space));
  pause_action_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(pause_action_, &QAction::toggled, this, &LiveView::setPaused);
  mark_action_ = new QAction(tr("Mark in live view"), this);
  mark_action_->setShortcut(QKeySequence(Qt::Key_M));
  mark_action_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  connect(mark_action_, &QAction::triggered, this, [this] { mark(); });
  addAction(pause_action_);
  addAction(mark_action_);
  connect(scroll_, &QScrollBar::valueChanged, this, [this](int v) {
    scrollTo(v * kScrollUnit);  // the user's move (updateScrollBar blocks the bar's signals)
  });
  updateScrollBar();

  auto* lay = new QHBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  lay->addLayout(plots, 1);
  lay->addWidget(box, 0);

  timer_.setInterval(kRoundMs / 4);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &LiveView::redraw);
  timer_.start();
}

LiveView::~LiveView() = default;

void LiveView::setSource(IoSource* source) {
  if (src_) disconnect(src_, nullptr, this, nullptr);
  src_ = source;
  clear();
  if (src_) connect(src_, &IoSource::samplesReady, this, &LiveView::onSamples);
}

void LiveView::setModel(std::shared_ptr<const predict::Model> m) {
  model_ = std::move(m);
  predictor_.reset();
  pred_ring_.clear();
  last_pred_ = {};
  if (model_) predictor_ = std::make_unique<predict::RealtimePredictor>(*model_, predict::kAppExpMode);
  panels_[3]->setPoints(1, {});
  updateModelReadouts();
}

void LiveView::setDelayMap(std::optional<eval::DelayMap> m) {
  delay_map_ = std::move(m);
  if (!delay_map_) delay_map_path_.clear();
  delay_clear_->setEnabled(delay_map_.has_value());
  updateModelReadouts();
}

QString LiveView::loadDelayMap(const QString& path) {
  try {
    std::ifstream in(path.toStdString());
    if (!in) return tr("%1 cannot be read").arg(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    eval::DelayMap m = eval::delay_map_from_json(j);
    delay_map_path_ = path;
    setDelayMap(std::move(m));
    emit delayMapChanged(path);
    return {};
  } catch (const std::exception& e) {
    return QStringLiteral("%1: %2").arg(path, QString::fromUtf8(e.what()));
  }
}

void LiveView::setTarget(std::optional<double> x_m) {
  target_ = x_m;
  updateModelReadouts();
}

void LiveView::updateModelReadouts() {
  if (!predictor_) {
    envelope_->setText(tr("No model loaded: no prediction."));
    envelope_->setStyleSheet(QString());
    close_now_ = false;
    close_label_->setText(QStringLiteral("\u2013"));
    close_label_->setStyleSheet(QString());
    delay_label_->setText(delay_map_ ? tr("Stopping-delay map loaded") : QStringLiteral("\u2013"));
    return;
  }
  const predict::Prediction& p = last_pred_;
  if (p.in_envelope()) {
    envelope_->setText(tr("Prediction +%1 ms: %2; inputs inside the training envelope")
                           .arg(model_->horizon * 1e3, 0, 'f', 0)
                           .arg(units_.format(Channel::x, p.x1)));
    envelope_->setStyleSheet(tone_style(Tone::ok));
  } else {
    QStringList out;
    const Channel ch[5] = {Channel::pn, Channel::pr, Channel::qs, Channel::temp, Channel::x};
    for (int i = 0; i < predict::kEnvelopeInputs; ++i) {
      if (!(p.out_of_envelope & (1u << i))) continue;
      const double e = p.excess[static_cast<std::size_t>(i)];
      if (i < 5)
        out << QStringLiteral("%1 %2%3").arg(
            QLatin1String(predict::kEnvelopeNames[static_cast<std::size_t>(i)]),
            e > 0 ? QStringLiteral("+") : QString(), units_.format(ch[i], e));
      else
        out << QStringLiteral("dx %1").arg(units_.format(Channel::x, e));
    }
    envelope_->setText(tr("Prediction +%1 ms: %2; outside the training envelope: %3")
                           .arg(model_->horizon * 1e3, 0, 'f', 0)
                           .arg(units_.format(Channel::x, p.x1), out.join(QStringLiteral(", "))));
    envelope_->setStyleSheet(tone_style(Tone::warning) + QStringLiteral(" font-weight: bold;"));
  }
  // the position one stopping delay ahead: the prediction, or with the map its
  // travel scaled to the delay of the latest readings
  closing_pred_ = p.x1;
  if (delay_map_) {
    eval::CommandState st;
    st.pn = last_features_.pn;
    st.pr = last_features_.pr;
    st.qs = last_features_.qs;
    st.temp = last_features_.temp;
    const double d = (*delay_map_)(st);
    closing_pred_ = last_features_.x + (p.x1 - last_features_.x) * d / model_->horizon;
    delay_label_->setText(tr("Closing law: stopping-delay map, %1 ms now").arg(d * 1e3, 0, 'f', 1));
  } else {
    delay_label_->setText(
        tr("Closing law: the model's horizon, %1 ms").arg(model_->horizon * 1e3, 0, 'f', 0));
  }
  // close now: extending towards the target and the position one delay ahead has reached it
  const bool was = close_now_;
  close_now_ = target_ && ring_.size() > 0 && last_features_.dx > 0 && last_features_.x < *target_ &&
               closing_pred_ >= *target_;
  if (close_now_ != was || close_label_->text().isEmpty()) {
    close_label_->setText(close_now_ ? tr("CLOSE NOW") : QStringLiteral("\u2013"));
    close_label_->setStyleSheet(close_now_ ? QStringLiteral("background: #c0141a; color: white;")
                                           : QString());
  }
}

void LiveView::clear() {
  ring_.clear();
  pred_ring_.clear();
  marks_.clear();
  mark_count_ = 0;
  setPaused(false);
  setCrosshair(std::numeric_limits<double>::quiet_NaN());
  dirty_ = true;
}

void LiveView::setWindowSeconds(double s) {
  window_s_ = std::clamp(s, kMinWindowSeconds, kHistorySeconds);
  dirty_ = true;
}

double LiveView::viewEnd() const {
  if (paused_) return view_t1_;
  return ring_.size() ? ring_.back().t : 0.0;
}

void LiveView::setPaused(bool on) {
  if (on == paused_) return;
  // the picture stands as last drawn
  view_t1_ = redraws_ > 0 ? round_t1_ : ring_.size() ? ring_.back().t : 0.0;
  paused_ = on;
  {
    const QSignalBlocker b(pause_action_);
    pause_action_->setChecked(on);
  }
  pause_label_->setText(on ? tr("PAUSED (acquiring) – Space: live") : QString());
  pause_label_->setStyleSheet(on ? tone_style(Tone::warning) + QStringLiteral(" font-weight: bold;")
                                 : QString());
  if (!on) dirty_ = true;
  emit pausedChanged(on);
}

void LiveView::scrollTo(double t) {
  if (ring_.size() == 0) return;
  setPaused(true);
  const double first = ring_.front().t, last = ring_.back().t;
  view_t1_ = std::clamp(t, std::min(last, first + window_s_), last);
  dirty_ = true;
}

void LiveView::zoomTime(double f, double at) {
  const double end = viewEnd();
  const double w = std::clamp(window_s_ * f, kMinWindowSeconds, kHistorySeconds);
  if (std::isfinite(at) && paused_) {
    // keep `at` where it is on the axis
    const double frac = (end - at) / window_s_;
    window_s_ = w;
    scrollTo(at + frac * w);
  } else {
    window_s_ = w;  // live: the window still ends at the newest sample
  }
  dirty_ = true;
}

double LiveView::mark(const QString& label) {
  const double t = ring_.size() ? ring_.back().t : 0.0;
  const QString l = label.isEmpty() ? tr("Mark %1").arg(++mark_count_) : label;
  marks_.append({t, l});
  updateMarkers();
  dirty_ = true;
  emit marked(t, l);
  return t;
}

void LiveView::updateMarkers() {
  for (PlotPanel* p : panels_) p->setMarkers(marks_);
}

void LiveView::setCrosshair(double t) {
  cursor_t_ = t;
  for (PlotPanel* p : panels_) p->setCursorX(t);
  cursor_label_->setText(crosshairText());
}

QString LiveView::crosshairText() const {
  if (!std::isfinite(cursor_t_) || ring_.size() == 0) return {};
  const Sample& s = ring_.at(ring_.nearest(cursor_t_));
  QStringList parts;
  parts << QStringLiteral("t = %1 s").arg(QLocale().toString(s.t, 'f', 3));
  const char* names[kChannelCount] = {"pn", "pr", "Qs", "T", "x"};
  for (int c = 0; c < kChannelCount; ++c) {
    const auto ch = static_cast<Channel>(c);
    parts << QString::fromLatin1(names[c]) + QLatin1Char(' ') + units_.format(ch, s.measured[ch]);
  }
  return parts.join(QLatin1Char('\n'));
}

void LiveView::updateScrollBar() {
  const QSignalBlocker block(scroll_);
  if (ring_.size() == 0) {
    scroll_->setRange(0, 0);
  } else {
    const double first = ring_.front().t, last = ring_.back().t;
    const int lo = static_cast<int>(std::lround(std::min(last, first + window_s_) / kScrollUnit));
    const int hi = static_cast<int>(std::lround(last / kScrollUnit));
    scroll_->setRange(lo, hi);
    scroll_->setPageStep(std::max(1, static_cast<int>(std::lround(window_s_ / kScrollUnit))));
    scroll_->setSingleStep(std::max(1, static_cast<int>(std::lround(0.1 * window_s_ / kScrollUnit))));
    scroll_->setValue(static_cast<int>(std::lround(viewEnd() / kScrollUnit)));
  }
}

void LiveView::keyPressEvent(QKeyEvent* e) {
  switch (e->key()) {
    case Qt::Key_Left:
      scrollTo(viewEnd() - 0.1 * window_s_);
      break;
    case Qt::Key_Right:
      scrollTo(viewEnd() + 0.1 * window_s_);
      break;
    case Qt::Key_PageUp:
      scrollTo(viewEnd() - window_s_);
      break;
    case Qt::Key_PageDown:
      scrollTo(viewEnd() + window_s_);
      break;
    case Qt::Key_Home:
      if (ring_.size()) scrollTo(ring_.front().t + window_s_);
      break;
    case Qt::Key_End:
      setPaused(false);
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomTime(0.5, cursor_t_);
      break;
    case Qt::Key_Minus:
      zoomTime(2.0, cursor_t_);
      break;
    default:
      QWidget::keyPressEvent(e);
      return;
  }
  e->accept();
}

void LiveView::setUnits(const Units& u) {
  const double pressure_ratio = u.scale(Quantity::pressure) / units_.scale(Quantity::pressure);
  units_ = u;
  const Quantity q[4] = {Quantity::pressure, Quantity::flow, Quantity::temperature, Quantity::displacement};
  for (size_t i = 0; i < panels_.size() && i < 4; ++i) panels_[i]->setValueTitle(units_.axisTitle(q[i]));
  if (!panels_.empty())
    panels_[0]->setYRange(panels_[0]->yMin() * pressure_ratio, panels_[0]->yMax() * pressure_ratio);
  if (ring_.size() > 0) {
    for (int c = 0; c < kChannelCount; ++c) {
      const auto ch = static_cast<Channel>(c);
      readouts_[static_cast<size_t>(c)]->setText(units_.format(ch, ring_.back().measured[ch]));
    }
  }
  dirty_ = true;
}

void LiveView::onSamples(const SampleBatch& batch) {
  ring_.push(std::span<const Sample>(batch.samples));
  if (predictor_ && ring_.size() >= 2 && !batch.samples.empty()) {
    // every sample through the real-time predictor (about 0.15 us each)
    const std::size_t n = std::min(ring_.size(), batch.samples.size());
    const double dt = ring_.back().t - ring_.at(ring_.size() - 2).t;
    const std::size_t w =
        dt > 0 ? predict::dx_samples_back(dt, model_->window, model_->slope_span) : ring_.size();
    std::vector<Sample> out;
    out.reserve(n);
    for (std::size_t i = ring_.size() - n; i < ring_.size(); ++i) {
      if (i < w) continue;
      const Sample& s = ring_.at(i);
      const Reading& r = s.measured;
      last_features_ = {r.pn,
                        r.pr,
                        r.qs,
                        r.temp,
                        r.x,
                        predict::dx_feature_of([this](std::size_t j) { return ring_.at(j).measured.x; }, i,
                                               dt, model_->window, model_->slope_span)};
      last_pred_ = predictor_->predict(last_features_);
      Sample ps;
      ps.t = s.t + model_->horizon;
      ps.measured.x = last_pred_.x1;
      out.push_back(ps);
    }
    pred_ring_.push(out);
    if (target_) updateModelReadouts();  // the indicator reacts within one batch
  }
  if (!paused_) dirty_ = true;  // paused, the picture stands
}

bool LiveView::eventFilter(QObject* o, QEvent* e) {
  if (e->type() == QEvent::Paint && !panels_.empty() && o == panels_[0]->canvas()) ++repaints_;
  auto* panel = qobject_cast<PlotPanel*>(o);
  if (!panel) return QWidget::eventFilter(o, e);
  switch (e->type()) {
    case QEvent::MouseMove: {
      const auto* m = static_cast<QMouseEvent*>(e);
      const bool inside = panel->plotArea().contains(m->position().toPoint());
      setCrosshair(inside ? panel->xAt(m->position().x()) : std::numeric_limits<double>::quiet_NaN());
      break;
    }
    case QEvent::Leave:
      setCrosshair(std::numeric_limits<double>::quiet_NaN());
      break;
    case QEvent::Wheel: {
      // the wheel zooms the time axis about the cursor (and pauses); with Shift it scrolls
      const auto* w = static_cast<QWheelEvent*>(e);
      const int steps = w->angleDelta().y() / 120;
      if (steps == 0) return true;
      if (w->modifiers() & Qt::ShiftModifier) {
        scrollTo(viewEnd() - steps * 0.1 * window_s_);
      } else {
        setPaused(true);
        zoomTime(std::pow(0.8, steps), panel->xAt(w->position().x()));
      }
      return true;
    }
    default:
      break;
  }
  return QWidget::eventFilter(o, e);
}

void LiveView::redraw() {
  // One panel per tick, in turn: each paint pass then costs a quarter of a
  // whole frame, so the GUI thread never stalls for the four plots at once.
  // A round starts on the first panel and fixes the time window for all four.
  if (ring_.size() == 0 || panels_.empty()) return;
  if (paused_ && ring_.pushed() != paused_shown_ &&
      (!readout_clock_.isValid() || readout_clock_.elapsed() >= 100)) {
    // paused: the numbers and the scroll bar still follow the acquisition, ten times a second
    paused_shown_ = ring_.pushed();
    readout_clock_.start();
    for (const ChannelInfo& ci : kChannels)
      readouts_[static_cast<size_t>(ci.ch)]->setText(units_.format(ci.ch, ring_.back().measured[ci.ch]));
    updateScrollBar();
  }
  const std::size_t k = next_panel_;
  if (k == 0) {
    if (!dirty_) return;
    // a long window decimates many samples per pixel: at most four rounds a second
    if (window_s_ > 60.0 && !paused_ && round_clock_.isValid() && round_clock_.elapsed() < 250) return;
    round_clock_.start();
    dirty_ = false;
    ++redraws_;
    round_t1_ = viewEnd();
    updateScrollBar();
  }
  next_panel_ = (k + 1) % panels_.size();
  const double t1 = round_t1_;
  const double t0 = t1 - window_s_;
  double lo = 1e300, hi = -1e300;
  int series = 0;
  PlotPanel* p = panels_[k];
  for (const ChannelInfo& ci : kChannels) {
    if (static_cast<std::size_t>(ci.panel) != k) continue;
    const int buckets = std::max(50, p->plotArea().width());
    ring_.decimate(ci.ch, t0, t1, buckets, units_.scale(ci.ch), scratch_);
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(scratch_.size()));
    for (const PlotPoint& q : scratch_) {
      pts.append(QPointF(q.x, q.y));
      lo = std::min(lo, q.y);
      hi = std::max(hi, q.y);
    }
    p->setPoints(series++, pts);
  }
  if (k == 3 && predictor_ && pred_ring_.size() > 0) {
    pred_ring_.decimate(Channel::x, t0, t1 + model_->horizon, std::max(50, p->plotArea().width()),
                        units_.scale(Channel::x), scratch_);
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(scratch_.size()));
    for (const PlotPoint& q : scratch_) pts.append(QPointF(q.x, q.y));
    p->setPoints(1, pts);
  }
  // numbers change ten times a second (readable, and text layout is the dearest part of a frame)
  const bool readouts_due = k == 0 && (!readout_clock_.isValid() || readout_clock_.elapsed() >= 100);
  if (readouts_due) readout_clock_.start();
  if (readouts_due && predictor_) updateModelReadouts();
  if (readouts_due) {
    for (const ChannelInfo& ci : kChannels)
      readouts_[static_cast<size_t>(ci.ch)]->setText(units_.format(ci.ch, ring_.back().measured[ci.ch]));
    if (std::isfinite(cursor_t_)) cursor_label_->setText(crosshairText());
  }
  // with a model the time axis runs one horizon past the last sample: the
  // prediction's lead over the measured curve is what the overlay shows
  const double lead = predictor_ ? model_->horizon : 0.0;
  p->setXRange(std::max(0.0, t0), std::max(t1, window_s_) + lead);
  // value ranges: pressures and flow from zero, temperature around the data; grow at once, shrink slowly
  if (k < 3 && lo <= hi) {
    if (k < 2) {
      const double want = nice_ceil(std::max(hi * 1.15, 1.0));
      if (want > p->yMax() || want < 0.5 * p->yMax()) p->setYRange(0, want);
    } else {
      const double a = std::floor(lo - 1.0), b = std::ceil(hi + 1.0);
      if (lo < p->yMin() || hi > p->yMax() || (p->yMax() - p->yMin()) > 4 * (b - a)) p->setYRange(a, b);
    }
  }
}

}  // namespace hydrocast::ui
