// SPDX-License-Identifier: GPL-3.0-or-later
#include "presenters/acceptance_run.hpp"

#include <QCoreApplication>
#include <QEventLoop>
#include <filesystem>
#include <memory>

#include "accept/twin_runner.hpp"
#include "data/campaign_store.hpp"
#include "io/rig_link_port.hpp"
#include "io/serial_line_source.hpp"
#include "sources/io_source.hpp"

namespace hydrocast::ui {

namespace {
std::filesystem::path part_of(const std::filesystem::path& out) {
  std::filesystem::path p = out;
  p += ".part";
  return p;
}

/// The device behind `l` as an io::Source, owned by the calling thread.
std::unique_ptr<io::Source> open_link(const AcceptanceLink& l) {
  io::LinkSettings s;  // the simulated rig's register map: its holding registers take the plan's set points
  s.wire = l.kind == AcceptanceLink::Kind::serial_line ? io::Wire::line : io::Wire::modbus_rtu;
  s.port = l.port;
  s.baud = l.baud;
  s.unit = l.unit;
  return io::open_link(s);
}
}  // namespace

QString AcceptanceLink::describe() const {
  switch (kind) {
    case Kind::twin:
      break;
    case Kind::serial_line:
      return QCoreApplication::translate("hydrocast::ui::AcceptanceRunner", "Serial line %1, %2 Bd")
          .arg(port)
          .arg(baud > 0 ? baud : io::SerialLineOptions{}.baud);
    case Kind::modbus_rtu:
      return QCoreApplication::translate("hydrocast::ui::AcceptanceRunner", "Modbus RTU %1").arg(port);
  }
  return QCoreApplication::translate("hydrocast::ui::AcceptanceRunner", "Simulated rig (in process)");
}

std::optional<accept::Run> interrupted_run(const QString& campaign) {
  const auto part = part_of(campaign.toStdString());
  if (campaign.isEmpty() || !std::filesystem::exists(part)) return std::nullopt;
  try {
    const CampaignStore store = CampaignStore::open(part);
    return accept::load_run(store);
  } catch (const std::exception&) {
    return std::nullopt;  // not a campaign HydroCast can read: started afresh
  }
}

AcceptanceRunner::AcceptanceRunner(QObject* parent) : QObject(parent) {}

AcceptanceRunner::~AcceptanceRunner() { cancel(); }

bool AcceptanceRunner::paused() const {
  std::lock_guard<std::mutex> l(m_);
  return paused_;
}

void AcceptanceRunner::answer(const QString& text) {
  {
    std::lock_guard<std::mutex> l(m_);
    answer_ = text.toStdString();
  }
  cv_.notify_all();
}

void AcceptanceRunner::setPaused(bool p) {
  {
    std::lock_guard<std::mutex> l(m_);
    paused_ = p;
  }
  cv_.notify_all();
}

void AcceptanceRunner::cancel() {
  {
    std::lock_guard<std::mutex> l(m_);
    cancel_ = true;
  }
  job_.cancel();
  cv_.notify_all();
}

std::optional<std::string> AcceptanceRunner::wait_answer(const accept::Prompt& p) {
  std::unique_lock<std::mutex> l(m_);
  cv_.wait(l, [&] { return answer_.has_value() || cancel_; });
  if (cancel_) return std::nullopt;
  std::string a = *answer_;
  answer_.reset();
  return a.empty() ? p.default_answer : a;
}

bool AcceptanceRunner::wait_unpaused() {
  std::unique_lock<std::mutex> l(m_);
  cv_.wait(l, [&] { return !paused_ || cancel_; });
  return !cancel_;
}

bool AcceptanceRunner::start(const AcceptanceRequest& req) {
  if (job_.running()) {
    emit failed(tr("An acceptance run is running already."));
    return false;
  }
  try {
    accept::validate_plan(req.plan, req.rig);
  } catch (const accept::PlanError& e) {
    emit failed(tr("The plan cannot run on this rig: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  if (req.link.kind != AcceptanceLink::Kind::twin && req.link.port.isEmpty()) {
    emit failed(tr("Choose the serial port of the rig."));
    return false;
  }
  const std::filesystem::path out = req.campaign.toStdString();
  if (req.campaign.isEmpty() || std::filesystem::exists(out)) {
    emit failed(tr("Choose a new campaign file (this one exists): %1").arg(req.campaign));
    return false;
  }
  {
    std::lock_guard<std::mutex> l(m_);
    cancel_ = paused_ = false;
    answer_.reset();
  }
  return job_.start<AcceptanceResult>(
      [this, req, out] {
        accept::TwinRunOptions opt;
        opt.seed = req.seed;
        opt.progress = [this](int i, int n, accept::StepId id) {
          const QString step = QString::fromUtf8(std::string(accept::to_string(id)).c_str());
          if (i < n) job_.post([this, i, n, step] { emit stepStarted(i, n, step); });
          return i >= n || wait_unpaused();
        };
        opt.ask = [this](accept::StepId id, const accept::Prompt& p) {
          const QString step = QString::fromUtf8(std::string(accept::to_string(id)).c_str());
          const QString text = QString::fromStdString(p.text), unit = QString::fromStdString(p.unit),
                        def = QString::fromStdString(p.default_answer);
          const bool reading = p.reading;
          job_.post([this, step, text, reading, unit, def] { emit prompt(step, text, reading, unit, def); });
          return wait_answer(p);
        };
        AcceptanceResult r;
        r.rig = req.rig;
        const std::filesystem::path part = part_of(out);
        std::optional<accept::Run> partial;
        if (req.resume) partial = interrupted_run(req.campaign);
        if (!partial) std::filesystem::remove(part);
        {
          CampaignStore store = partial ? CampaignStore::open(part) : CampaignStore::create(part);
          const bool over_link = req.link.kind != AcceptanceLink::Kind::twin;
          if (!partial) {
            accept::init_campaign(store, req.rig, req.plan, over_link ? "acquired" : "simulated");
            if (over_link) store.set_meta("port", req.link.port.toStdString());
          }
          accept::RunWriter writer(store);
          if (partial) {
            // a step aborted last time runs again: its stored records leave the run
            for (const auto& [step, why] : partial->aborted) {
              (void)why;
              try {
                writer.supersede(accept::step_id_from_string(step));
              } catch (const accept::PlanError&) {
              }
            }
            opt.resume = &*partial;
          }
          opt.step_done = [&writer](const accept::Run& run) { writer.write(run); };
          if (over_link) {
            // the device's source lives on this thread: RigLinkPort runs this thread's event loop while it
            // waits for samples (the event dispatcher is made before the port opens its notifiers)
            QEventLoop dispatcher;
            (void)dispatcher;
            const auto link = open_link(req.link);
            io::RigLinkPort port(*link, req.rig);
            link->start();
            try {
              r.run = accept::run_plan(port, req.plan, req.info, opt);
            } catch (const std::runtime_error& e) {
              link->stop();
              // what ran is stored step by step: the .part file stays for Resume
              throw std::runtime_error(tr("%1 (%2). The steps finished are kept; Resume continues the run.")
                                           .arg(QString::fromUtf8(e.what()), req.link.describe())
                                           .toStdString());
            }
            link->stop();
          } else {
            r.run = accept::run_plan_on_twin(req.rig, req.plan, req.info, opt);
          }
          writer.write(r.run);
        }
        r.verdict = accept::judge(r.run, req.rig);
        std::filesystem::rename(part, out);
        r.campaign = QString::fromStdString(out.string());
        return r;
      },
      [this](std::shared_ptr<AcceptanceResult> r) {
        result_ = std::move(r);
        emit finished(result_->verdict.pass);
      },
      [this](const QString& msg) { emit failed(msg); });
}

}  // namespace hydrocast::ui
