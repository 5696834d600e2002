// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/cv_curves.hpp"

#include <QCoreApplication>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

namespace hydrocast::ui {

void CvCurves::clear() {
  scores_.clear();
  tasks_ = 0;
}

void CvCurves::add(const QString& stage, const QList<int>& hidden, int fold, double score) {
  auto& v = scores_[stage][std::vector<int>(hidden.begin(), hidden.end())];
  if (fold >= static_cast<int>(v.size())) v.resize(static_cast<std::size_t>(fold) + 1, std::nan(""));
  v[static_cast<std::size_t>(fold)] = score;
  ++tasks_;
}

double CvCurves::mean(const QString& stage, const std::vector<int>& hidden) const {
  const auto s = scores_.find(stage);
  if (s == scores_.end()) return std::nan("");
  const auto h = s->second.find(hidden);
  if (h == s->second.end()) return std::nan("");
  double sum = 0;
  int n = 0;
  for (double v : h->second)
    if (std::isfinite(v)) sum += v, ++n;
  return n ? sum / n : std::nan("");
}

int CvCurves::folds(const QString& stage, const std::vector<int>& hidden) const {
  const auto s = scores_.find(stage);
  if (s == scores_.end()) return 0;
  const auto h = s->second.find(hidden);
  if (h == s->second.end()) return 0;
  int n = 0;
  for (double v : h->second) n += std::isfinite(v) ? 1 : 0;
  return n;
}

report::Chart CvCurves::curves(const QString& title, const QStringList& stages) const {
  report::Chart c;
  c.kind = report::Chart::Kind::xy;
  c.id = QStringLiteral("cv-curves");
  c.title = title;
  c.x.label = tr("hidden nodes");
  c.y.label = tr("normalised CV MSE");
  c.y.log = true;
  for (const QString& st : stages) {
    report::Series s;
    s.name = st;
    s.style = report::Series::Style::line_points;
    const auto it = scores_.find(st);
    if (it != scores_.end())
      for (const auto& [h, v] : it->second) {
        if (h.size() != 1) continue;
        const double m = mean(st, h);
        if (std::isfinite(m) && m > 0) s.points.emplace_back(h[0], m);
      }
    c.series.push_back(std::move(s));
  }
  return c;
}

report::Chart CvCurves::pairMap(const std::vector<int>& pick) const {
  report::Chart c;
  c.kind = report::Chart::Kind::heatmap;
  c.id = QStringLiteral("pair-map");
  c.title = tr("Stage 2: normalised CV MSE over node pairs (log10)");
  c.x.label = tr("nodes, second hidden layer");
  c.y.label = tr("nodes, first hidden layer");
  c.cell_unit = QStringLiteral("log10");
  std::set<int> n1, n2;
  const auto it = scores_.find(QStringLiteral("stage2"));
  if (it == scores_.end()) return c;
  for (const auto& [h, v] : it->second)
    if (h.size() == 2) n1.insert(h[0]), n2.insert(h[1]);
  const std::vector<int> rows(n1.begin(), n1.end()), cols(n2.begin(), n2.end());
  for (int a : rows) c.rows.push_back(QString::number(a));
  for (int b : cols) c.categories.push_back(QString::number(b));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::vector<double> line;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double m = mean(QStringLiteral("stage2"), {rows[r], cols[k]});
      line.push_back(std::isfinite(m) && m > 0 ? std::log10(m) : std::numeric_limits<double>::quiet_NaN());
      if (pick.size() == 2 && pick[0] == rows[r] && pick[1] == cols[k])
        c.marked = QPointF(static_cast<double>(k), static_cast<double>(r));
    }
    c.cells.push_back(std::move(line));
  }
  return c;
}

}  // namespace hydrocast::ui
