#include "presenters/training_run.hpp"

#include <QMetaObject>
#include <QPointer>
#include <chrono>
#include <filesystem>
#include <mutex>

#include "predict/model_file.hpp"

namespace hydrocast::ui {

TrainingRun::TrainingRun(QObject* parent) : QObject(parent) {}

TrainingRun::~TrainingRun() {
  cancel_ = true;
  join();
}

void TrainingRun::join() {
  if (thread_.joinable()) thread_.join();
}

void TrainingRun::cancel() { cancel_ = true; }

bool TrainingRun::start(const TrainingRequest& request) {
  if (running_) {
    emit failed(tr("a training is running already"));
    return false;
  }
  join();
  if (request.campaign.isEmpty()) {
    emit failed(tr("no campaign to train on: open or record one first"));
    return false;
  }
  if (request.model.isEmpty()) {
    emit failed(tr("no model file given"));
    return false;
  }
  cancel_ = false;
  running_ = true;
  QPointer<TrainingRun> self(this);
  thread_ = std::thread([this, self, request] {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto last = t0 - std::chrono::seconds(1);
    const auto post = [self](auto fn) {
      QMetaObject::invokeMethod(
          self.data(),
          [self, fn] {
            if (self) fn(self.data());
          },
          Qt::QueuedConnection);
    };
    eval::TrainOptions opt = request.options;
    opt.progress = [&](double f, const std::string& what) {
      if (cancel_) return false;
      const auto now = Clock::now();
      if (now - last >= std::chrono::milliseconds(100) || f >= 1.0) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        const double eta = f > 0.02 ? el * (1.0 - f) / f : -1.0;
        const QString w = QString::fromStdString(what);
        post([f, w, eta](TrainingRun* r) { emit r->progress(f, w, eta); });
      }
      return true;
    };
    opt.cv_task = [&](const std::string& stage, const std::vector<int>& hidden, int fold, double score) {
      const QString s = QString::fromStdString(stage);
      const QList<int> h(hidden.begin(), hidden.end());
      post([s, h, fold, score](TrainingRun* r) { emit r->cvTask(s, h, fold, score); });
    };
    try {
      const eval::CampaignData data = eval::load_campaign(request.campaign.toStdString());
      if (cancel_) throw eval::EvalError("training cancelled");
      const eval::TrainOutput out = eval::train_model(data, opt);
      if (cancel_) throw eval::EvalError("training cancelled");
      const std::filesystem::path target = request.model.toStdString();
      std::filesystem::path part = target;
      part += ".part";
      predict::save_model(out.model, part.string());
      std::filesystem::rename(part, target);
      const QString summary = QString::fromStdString(out.summary.dump());
      const double secs = std::chrono::duration<double>(Clock::now() - t0).count();
      const QString path = request.model;
      post([path, summary, secs](TrainingRun* r) {
        r->running_ = false;
        emit r->finished(path, summary, secs);
      });
    } catch (const std::exception& e) {
      const bool was_cancel = cancel_.load();
      const QString msg = QString::fromUtf8(e.what());
      std::error_code ec;
      std::filesystem::path part = request.model.toStdString();
      part += ".part";
      std::filesystem::remove(part, ec);
      post([was_cancel, msg](TrainingRun* r) {
        r->running_ = false;
        if (was_cancel)
          emit r->cancelled();
        else
          emit r->failed(msg);
      });
    }
  });
  return true;
}

}  // namespace hydrocast::ui
