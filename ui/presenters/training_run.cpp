// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/training_run.hpp"

#include <chrono>
#include <filesystem>

#include "predict/model_file.hpp"

namespace hydrocast::ui {

TrainingRun::TrainingRun(QObject* parent) : QObject(parent) {}

namespace {
struct Trained {
  QString path, summary;
  double seconds = 0.0;
};
}  // namespace

bool TrainingRun::start(const TrainingRequest& request) {
  if (job_.running()) {
    emit failed(tr("a training is running already"));
    return false;
  }
  if (request.campaign.isEmpty()) {
    emit failed(tr("no campaign to train on: open or record one first"));
    return false;
  }
  if (request.model.isEmpty()) {
    emit failed(tr("no model file given"));
    return false;
  }
  auto work = [this, request]() -> Trained {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto last = t0 - std::chrono::seconds(1);
    eval::TrainOptions opt = request.options;
    opt.progress = [&](double f, const std::string& what) {
      if (job_.cancelled()) return false;
      const auto now = Clock::now();
      if (now - last >= std::chrono::milliseconds(100) || f >= 1.0) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        const double eta = f > 0.02 ? el * (1.0 - f) / f : -1.0;
        const QString w = QString::fromStdString(what);
        job_.post([this, f, w, eta] { emit progress(f, w, eta); });
      }
      return true;
    };
    opt.cv_task = [&](const std::string& stage, const std::vector<int>& hidden, int fold, double score) {
      const QString s = QString::fromStdString(stage);
      const QList<int> h(hidden.begin(), hidden.end());
      job_.post([this, s, h, fold, score] { emit cvTask(s, h, fold, score); });
    };
    const std::filesystem::path target = request.model.toStdString();
    std::filesystem::path part = target;
    part += ".part";
    try {
      const eval::CampaignData data = eval::load_campaign(request.campaign.toStdString());
      if (job_.cancelled()) throw eval::EvalError("training cancelled");
      const eval::TrainOutput out = eval::train_model(data, opt);
      if (job_.cancelled()) throw eval::EvalError("training cancelled");
      predict::save_model(out.model, part.string());
      std::filesystem::rename(part, target);
      return {request.model, QString::fromStdString(out.model.summary_json),
              std::chrono::duration<double>(Clock::now() - t0).count()};
    } catch (...) {
      std::error_code ec;
      std::filesystem::remove(part, ec);  // a failed or cancelled run leaves no partial model
      throw;
    }
  };
  return job_.start<Trained>(
      work, [this](std::shared_ptr<Trained> t) { emit finished(t->path, t->summary, t->seconds); },
      [this](const QString& message) {
        if (job_.cancelled())
          emit cancelled();
        else
          emit failed(message);
      });
}

}  // namespace hydrocast::ui
