// SPDX-License-Identifier: GPL-3.0-or-later
// The live view: the five channels against device time (pressures, flow,
// temperature, displacement) with units, a legend and numeric readouts.
// Samples go into the view's ring buffer at tick rate; a redraw timer
// decimates the visible window to the plot width and replaces the series.
// The ring holds the last 10 minutes at 1 kHz at full resolution: the
// picture can be paused (Space) while acquisition goes on, scrolled back
// (scroll bar, arrow keys, Shift + wheel), its time axis zoomed (wheel about
// the cursor, + and -), read off with a crosshair, and marked (M: a labelled
// mark in the plots and the event log).
#pragma once

#include <QElapsedTimer>
#include <QLabel>
#include <QList>
#include <QPair>
#include <QTimer>
#include <QWidget>
#include <algorithm>
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "eval/positioning.hpp"
#include "plot/sample_ring.hpp"
#include "predict/realtime.hpp"
#include "settings/units.hpp"
#include "sources/io_source.hpp"

class QAction;
class QCheckBox;
class QDoubleSpinBox;
class QPushButton;
class QScrollBar;

namespace hydrocast::ui {

class PlotPanel;

class LiveView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveView(QWidget* parent = nullptr);
  ~LiveView() override;
  void setSource(IoSource* source);
  void setWindowSeconds(double s);
  double windowSeconds() const { return window_s_; }
  /// The ring's reach at 1 kHz [s], and the longest window.
  static constexpr double kHistorySeconds = 600.0;
  static constexpr double kMinWindowSeconds = 0.5;

  /// Pausing: the picture stands (samples still go into the ring), to be scrolled and zoomed.
  void setPaused(bool on);
  bool paused() const { return paused_; }
  /// The device time the view ends at: the newest sample when live.
  double viewEnd() const;
  /// Shows the window ending at device time t (pauses; kept within what the ring holds).
  void scrollTo(double t);
  /// Scales the time window by f about device time `at` (NaN: about its end), within 0.5 s .. 10 min.
  void zoomTime(double f, double at = std::numeric_limits<double>::quiet_NaN());
  /// Drops a mark at the newest sample's device time (label: "Mark N" when empty); emits marked.
  double mark(const QString& label = {});
  const QList<QPair<double, QString>>& marks() const { return marks_; }
  /// The crosshair at device time t (NaN: none) and its read-out of the sample nearest t.
  void setCrosshair(double t);
  QString crosshairText() const;
  QLabel* crosshairLabel() const { return cursor_label_; }
  QScrollBar* scrollBar() const { return scroll_; }
  QAction* pauseAction() const { return pause_action_; }
  QAction* markAction() const { return mark_action_; }
  /// Units of the axis titles, curves and readouts (settings/units.hpp).
  void setUnits(const Units& u);
  const Units& units() const { return units_; }
  /// The readout label of a channel (its text is Units::format of the last sample).
  QLabel* readout(Channel c) const { return readouts_[static_cast<size_t>(c)]; }
  /// Time for one redraw of all four plots (they are drawn one per tick, in turn).
  void setRedrawInterval(int ms) { timer_.setInterval(std::max(1, ms / 4)); }
  /// Repaints of the plots so far (counted on the first plot's canvas).
  qint64 repaints() const { return repaints_; }
  qint64 redraws() const { return redraws_; }
  const std::vector<PlotPanel*>& panels() const { return panels_; }
  /// Colours of the series, in channel order pn, pr, Qs, T, x.
  static QColor channelColor(Channel c);
  const SampleRing& ring() const { return ring_; }

  /// With a model, the displacement plot overlays its prediction one horizon
  /// ahead (drawn at t0 + horizon, so it leads the measured curve), and the
  /// readings say whether the inputs are inside the model's training
  /// envelope. Null: no overlay.
  void setModel(std::shared_ptr<const predict::Model> m);
  bool hasModel() const { return predictor_ != nullptr; }
  /// The last prediction and the readings it was made from.
  const predict::Prediction& lastPrediction() const { return last_pred_; }
  const predict::Features& lastFeatures() const { return last_features_; }
  /// Predictions so far (at t0 + horizon).
  const SampleRing& predictions() const { return pred_ring_; }
  /// A target position [m] for the "close now" indicator (nullopt: none):
  /// on while the piston extends towards the target and the predicted
  /// displacement one horizon ahead has reached it.
  void setTarget(std::optional<double> x_m);
  bool closeNow() const { return close_now_; }
  /// The stopping-delay map of `hydrocast-cli position` (docs/positioning.md):
  /// with it the indicator compares the target with the model's predicted
  /// travel scaled to the delay of the latest readings, x0 + (x1 - x0) d / h,
  /// as the experiment's model strategy does; without it with x1.
  void setDelayMap(std::optional<eval::DelayMap> m);
  bool hasDelayMap() const { return delay_map_.has_value(); }
  /// Reads the map from a `position --json` file; on success remembers the
  /// path and emits delayMapChanged, else returns the error (the map is kept).
  QString loadDelayMap(const QString& path);
  QString delayMapPath() const { return delay_map_path_; }
  /// The position the close-now indicator compares with the target [m].
  double closingPrediction() const { return closing_pred_; }
  QLabel* delayLabel() const { return delay_label_; }
  QLabel* envelopeLabel() const { return envelope_; }
  QLabel* closeNowLabel() const { return close_label_; }

 signals:
  /// A map was loaded (path) or removed (empty).
  void delayMapChanged(const QString& path);
  /// A mark was dropped at device time t.
  void marked(double t, const QString& label);
  void pausedChanged(bool paused);

 public slots:
  void onSamples(const hydrocast::io::SampleBatch& batch);
  void clear();

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  void redraw();
  void updateScrollBar();
  void updateMarkers();
  IoSource* src_ = nullptr;
  SampleRing ring_;
  Units units_;
  std::vector<PlotPanel*> panels_;
  std::array<QLabel*, kChannelCount> readouts_{};
  QTimer timer_;
  static constexpr int kRoundMs = 24;  ///< one redraw of every plot: about 40 per second
  bool dirty_ = false;
  std::size_t next_panel_ = 0;
  double round_t1_ = 0.0;
  double window_s_ = 10.0;
  qint64 repaints_ = 0, redraws_ = 0;
  std::vector<PlotPoint> scratch_;
  std::shared_ptr<const predict::Model> model_;
  std::unique_ptr<predict::RealtimePredictor> predictor_;
  SampleRing pred_ring_;
  predict::Prediction last_pred_;
  predict::Features last_features_;
  std::optional<double> target_;
  bool close_now_ = false;
  std::optional<eval::DelayMap> delay_map_;
  QString delay_map_path_;
  double closing_pred_ = 0.0;
  QLabel* delay_label_ = nullptr;
  QPushButton* delay_clear_ = nullptr;
  QElapsedTimer readout_clock_;  ///< the numbers change ten times a second
  QLabel* envelope_ = nullptr;
  QLabel* close_label_ = nullptr;
  QDoubleSpinBox* target_box_ = nullptr;
  QCheckBox* target_on_ = nullptr;
  bool paused_ = false;
  double view_t1_ = 0.0;          ///< the view's end while paused
  std::size_t paused_shown_ = 0;  ///< ring_.pushed() when the readings were last set while paused
  double cursor_t_ = std::numeric_limits<double>::quiet_NaN();
  QList<QPair<double, QString>> marks_;
  int mark_count_ = 0;
  QScrollBar* scroll_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QLabel* pause_label_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* mark_action_ = nullptr;
  QElapsedTimer round_clock_;  ///< long windows redraw at most four times a second
  void updateModelReadouts();
};

}  // namespace hydrocast::ui
