// SPDX-License-Identifier: GPL-3.0-or-later
// The node-search curves of the training view as they fill in: every
// (candidate, fold) score reported by the search, averaged per candidate
// over the folds done so far, as the report's charts: CV error against
// hidden nodes for stages 1 and 3 and the single network's one-layer
// candidates (paper Figs. 8, 9, 13), and the stage-2 pair map (Table 1).
#pragma once

#include <QCoreApplication>
#include <QList>
#include <QString>
#include <map>
#include <vector>

#include "report/chart.hpp"

namespace hydrocast::ui {

class CvCurves {
  Q_DECLARE_TR_FUNCTIONS(CvCurves)

 public:
  void clear();
  void add(const QString& stage, const QList<int>& hidden, int fold, double score);
  /// Mean over the folds reported so far (NaN if none).
  double mean(const QString& stage, const std::vector<int>& hidden) const;
  int folds(const QString& stage, const std::vector<int>& hidden) const;
  int tasks() const { return tasks_; }
  /// Normalised CV MSE against nodes of the one-layer candidates of the stages given.
  report::Chart curves(const QString& title, const QStringList& stages) const;
  /// Stage 2's (n1, n2) pairs as a heat map of log10(CV MSE); `pick` outlines a pair.
  report::Chart pairMap(const std::vector<int>& pick = {}) const;

 private:
  std::map<QString, std::map<std::vector<int>, std::vector<double>>> scores_;
  int tasks_ = 0;
};

}  // namespace hydrocast::ui
