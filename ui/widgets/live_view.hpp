// The live view: the five channels against device time (pressures, flow,
// temperature, displacement) with units, a legend and numeric readouts.
// Samples go into the view's ring buffer at tick rate; a redraw timer
// decimates the visible window to the plot width and replaces the series.
#pragma once

#include <QElapsedTimer>
#include <QLabel>
#include <QTimer>
#include <QWidget>
#include <array>
#include <vector>

#include "plot/sample_ring.hpp"
#include "sources/sample_source.hpp"

namespace hydrocast::ui {

class PlotPanel;

class LiveView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveView(QWidget* parent = nullptr);
  ~LiveView() override;
  void setSource(SampleSource* source);
  void setWindowSeconds(double s) { window_s_ = s; }
  void setRedrawInterval(int ms) { timer_.setInterval(ms); }
  /// Repaints of the plots so far (counted on the first plot's canvas).
  qint64 repaints() const { return repaints_; }
  qint64 redraws() const { return redraws_; }
  const std::vector<PlotPanel*>& panels() const { return panels_; }
  /// Colours of the series, in channel order pn, pr, Qs, T, x.
  static QColor channelColor(Channel c);
  const SampleRing& ring() const { return ring_; }

 public slots:
  void onSamples(const hydrocast::ui::SampleBatch& batch);
  void clear();

 protected:
  bool eventFilter(QObject* o, QEvent* e) override;

 private:
  void redraw();
  SampleSource* src_ = nullptr;
  SampleRing ring_;
  std::vector<PlotPanel*> panels_;
  std::array<QLabel*, kChannelCount> readouts_{};
  QTimer timer_;
  bool dirty_ = false;
  double window_s_ = 10.0;
  qint64 repaints_ = 0, redraws_ = 0;
  std::vector<PlotPoint> scratch_;
};

}  // namespace hydrocast::ui
