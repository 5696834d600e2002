// The live view: the five channels against device time (pressures, flow,
// temperature, displacement) with units, a legend and numeric readouts.
// Samples go into the view's ring buffer at tick rate; a redraw timer
// decimates the visible window to the plot width and replaces the series.
#pragma once

#include <QElapsedTimer>
#include <QLabel>
#include <QTimer>
#include <QWidget>
#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "plot/sample_ring.hpp"
#include "predict/realtime.hpp"
#include "settings/units.hpp"
#include "sources/sample_source.hpp"

class QCheckBox;
class QDoubleSpinBox;

namespace hydrocast::ui {

class PlotPanel;

class LiveView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveView(QWidget* parent = nullptr);
  ~LiveView() override;
  void setSource(SampleSource* source);
  void setWindowSeconds(double s) { window_s_ = s; }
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
  QLabel* envelopeLabel() const { return envelope_; }
  QLabel* closeNowLabel() const { return close_label_; }

 public slots:
  void onSamples(const hydrocast::ui::SampleBatch& batch);
  void clear();

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void redraw();
  SampleSource* src_ = nullptr;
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
  QElapsedTimer readout_clock_;  ///< the numbers change ten times a second
  QLabel* envelope_ = nullptr;
  QLabel* close_label_ = nullptr;
  QDoubleSpinBox* target_box_ = nullptr;
  QCheckBox* target_on_ = nullptr;
  void updateModelReadouts();
};

}  // namespace hydrocast::ui
