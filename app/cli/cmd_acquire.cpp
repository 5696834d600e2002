// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast-cli acquire: records from a DAQ device (or hydrocast-rig) on a
// serial port into a campaign store, with stroke detection and link
// statistics (docs/acquisition.md).
#ifdef HC_HAVE_IO
#include <QCoreApplication>
#include <QDate>
#include <QElapsedTimer>
#include <QSettings>
#include <QTimer>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "accept/judge.hpp"
#include "cli.hpp"
#include "data/campaign_store.hpp"
#include "io/acquisition_session.hpp"
#include "io/link.hpp"
#include "io/modbus_map.hpp"
#include "io/rig_link_port.hpp"
#include "io/text_profile.hpp"
#include "rig/rig_config.hpp"

namespace hydrocast::cli {
namespace {

/// The options that make the link; --last takes them from the last working link instead.
constexpr const char* kLinkOptions[] = {"port", "wire",     "host",    "baud", "profile",
                                        "map",  "slave-id", "poll-hz", "rate", "calibration"};

/// The desktop app's settings (app/gui/main.cpp names them), where the last working link is remembered.
QSettings app_settings() { return QSettings(QStringLiteral("HydroCast"), QStringLiteral("hydrocast")); }

/// The link as the options give it (--port, --wire, ...). Throws UsageError.
io::LinkSettings link_from_options(const Options& o) {
  if (!o.has("port")) throw UsageError("missing required option --port PATH (or --last)");
  io::LinkSettings ls;
  try {
    ls.wire = io::wire_from_string(o.str("wire"));
  } catch (const std::invalid_argument&) {
    throw UsageError("--wire must be line, modbus, text or modbus-tcp");
  }
  const bool tcp = ls.wire == io::Wire::modbus_tcp;
  if (tcp != o.has("host")) throw UsageError("--host goes with --wire modbus-tcp, and modbus-tcp needs it");
  ls.port = QString::fromStdString(o.str("port"));
  if (tcp) {
    long tcp_port = 0;
    try {
      std::size_t used = 0;
      tcp_port = std::stol(o.str("port"), &used);
      if (used != o.str("port").size()) tcp_port = -1;
    } catch (const std::exception&) {
      tcp_port = -1;
    }
    if (tcp_port < 1 || tcp_port > 65535)
      throw UsageError("--wire modbus-tcp: --port must be a TCP port, 1..65535");
    ls.host = QString::fromStdString(o.str("host"));
    ls.tcp_port = static_cast<quint16>(tcp_port);
  }
  if (ls.wire == io::Wire::text && !o.has("profile")) throw UsageError("--wire text needs --profile FILE");
  if (o.integer("baud") < 0) throw UsageError("--baud must be a positive number of bit/s");
  if (o.num("poll-hz") < 0) throw UsageError("--poll-hz must be 0 or a positive rate in Hz");
  if (o.integer("slave-id") < 0 || o.integer("slave-id") > 247) throw UsageError("--slave-id must be 1..247");
  ls.baud = static_cast<qint32>(o.integer("baud"));
  ls.unit = static_cast<int>(o.integer("slave-id"));
  ls.map = QString::fromStdString(o.str("map"));
  ls.profile = QString::fromStdString(o.has("profile") ? o.str("profile") : std::string());
  ls.poll_hz = o.num("poll-hz");
  ls.rate_hz = static_cast<uint32_t>(o.integer("rate"));
  if (o.has("calibration")) {
    std::ifstream f(o.str("calibration"));
    if (!f) throw UsageError("cannot read " + o.str("calibration"));
    ls.calibration = io::Calibration::parse(std::string(std::istreambuf_iterator<char>(f), {}));
  }
  return ls;
}

/// An acceptance plan run over the link (the command line as the wizard, prompts answered by the plan's
/// defaults): docs/acceptance.md, "Over the serial link".
int run_plan_over_link(const Options& o, io::Source& link, const accept::Plan& plan,
                       const std::filesystem::path& path, const std::string& where) {
  const rig::RigConfig rigc = o.has("rig") ? rig::load_rig_file(o.str("rig")) : rig::default_rig();
  try {
    accept::validate_plan(plan, rigc);
  } catch (const accept::PlanError& e) {
    std::cerr << "hydrocast-cli acquire: the plan cannot run on rig '" << rigc.id << "': " << e.what()
              << '\n';
    return 1;
  }
  if (std::filesystem::exists(path)) throw UsageError("campaign file '" + path.string() + "' exists already");
  std::filesystem::path part = path;
  part += ".part";
  std::filesystem::remove(part);
  io::RigLinkPort port(link, rigc);
  QElapsedTimer wall;
  wall.start();
  link.start();
  accept::RunInfo info;
  info.serial = o.str("serial");
  info.operator_name = o.str("operator");
  info.date = QDate::currentDate().toString(Qt::ISODate).toStdString();
  info.rig_id = rigc.id;
  accept::Run run;
  std::string failure;
  {
    CampaignStore store = CampaignStore::create(part);
    accept::init_campaign(store, rigc, plan, "acquired");
    store.set_meta("port", where);
    accept::RunWriter writer(store);
    accept::TwinRunOptions opt;
    Progress bar("acceptance");
    opt.progress = [&](int i, int n, accept::StepId id) {
      bar.update(static_cast<double>(i) / std::max(n, 1), std::string(accept::to_string(id)));
      return true;
    };
    opt.step_done = [&](const accept::Run& r) { writer.write(r); };
    try {
      run = accept::run_plan(port, plan, info, opt);
    } catch (const std::runtime_error& e) {
      failure = e.what();  // the link: what ran is stored, the campaign stays a .part file
    }
    bar.done();
    if (failure.empty()) writer.write(run);
  }
  link.stop();
  if (!failure.empty()) {
    std::cerr << "hydrocast-cli acquire: " << failure << "; the steps finished are in " << part.string()
              << '\n';
    return 1;
  }
  std::filesystem::rename(part, path);
  const accept::Verdict v = accept::judge(run, rigc);
  size_t samples = 0;
  for (const auto& r : run.records) samples += r.samples.size();
  const nlohmann::json j = {{"plan", plan.id},
                            {"records", run.records.size()},
                            {"samples", samples},
                            {"commands", port.commands_sent()},
                            {"sample_period_s", port.period()},
                            {"wall_s", wall.nsecsElapsed() * 1e-9},
                            {"aborted", run.aborted},
                            {"pass", v.pass},
                            {"campaign", path.string()}};
  if (o.on("json"))
    std::cout << j.dump() << std::endl;
  else
    std::printf("acceptance plan '%s' over %s: %zu records, %zu samples, %s -> %s\n", plan.id.c_str(),
                where.c_str(), run.records.size(), samples, v.pass ? "pass" : "FAIL", path.string().c_str());
  return run.aborted.empty() ? 0 : 1;
}

int cmd_acquire(const std::vector<std::string>& args) {
  Options o("acquire", "Records from a DAQ device on a serial port (or Modbus TCP) into a campaign file.");
  o.value("port", "PATH",
          "serial port (COM3, /dev/ttyUSB0, or a hydrocast-rig link); modbus-tcp: the TCP port (502)")
      .value("wire", "line|modbus|text|modbus-tcp",
             "wire protocol (text: one line of numbers per sample; modbus-tcp: an Ethernet I/O module)",
             "line")
      .value("host", "ADDRESS", "modbus-tcp: the device's address (name or IP)")
      .value("baud", "N",
             "baud rate (0: 921600 for line, the register map's for modbus, the profile's for text)", "0")
      .value("profile", "FILE", "text: the device's text profile (JSON, docs/text-stream.md)")
      .value("map", "FILE", "modbus: register map template (JSON), or hydrocast-rig / generic-daq",
             "hydrocast-rig")
      .value("slave-id", "N", "modbus: slave address (0: the register map's)", "0")
      .value("poll-hz", "HZ", "modbus: polls per second (0: as fast as the link allows)", "0")
      .value("rate", "HZ", "ask the device for this sample rate (0: keep its rate)", "0")
      .value("seconds", "S", "stop after S seconds (0: until interrupted)", "0")
      .value("campaign", "FILE", "campaign file: created, or appended to when it exists", std::nullopt, true)
      .value("stroke-flow", "LMIN",
             "drive strokes: speed-control valve 8 to LMIN L/min, then extend "
             "cylinder 12 (0: do not drive the rig)",
             "0")
      .value("calibration", "FILE", "calibration (JSON, docs/acquisition.md) applied on input")
      .value("protocol", "FILE",
             "an acceptance-test plan to run over the link (docs/acceptance.md) instead of recording")
      .value("rig", "FILE",
             "with --protocol: the rig file of the rig behind the link (default: the paper rig)")
      .value("serial", "S", "with --protocol: the cylinder's serial number", "DAQ-0001")
      .value("operator", "NAME", "with --protocol: who runs the test", "hydrocast-cli")
      .flag("last",
            "the link that worked last (wire, port or address, baud, map, profile, rates, calibration), "
            "in hydrocast or an earlier acquire; instead of --port, --wire and the other link options")
      .flag("json", "print one JSON object with the figures");
  if (!o.parse(args)) return 0;
  io::LinkSettings ls;
  if (o.on("last")) {
    for (const char* n : kLinkOptions)
      if (o.given(n))
        throw UsageError(std::string("--last takes the link from the last working settings: leave out --") +
                         n);
    const std::optional<io::LinkSettings> l = io::last_working(app_settings());
    if (!l) {
      std::cerr
          << "hydrocast-cli acquire: no link has worked yet (--last takes the last link that came up)\n";
      return 1;
    }
    ls = *l;
  } else {
    ls = link_from_options(o);
  }
  const bool tcp = ls.wire == io::Wire::modbus_tcp;
  const bool modbus = ls.wire == io::Wire::modbus_rtu || tcp, text = ls.wire == io::Wire::text;
  const std::string where =
      tcp ? ls.host.toStdString() + ":" + std::to_string(ls.tcp_port) : ls.port.toStdString();
  std::optional<io::TextProfile> profile;
  if (text) {
    try {
      profile = io::load_text_profile(ls.profile.toStdString());
    } catch (const io::TextProfileError& e) {
      throw UsageError(std::string("--profile: ") + e.what());
    }
    if (o.has("protocol")) throw UsageError("--protocol needs a device that takes commands (line or modbus)");
    if (o.num("stroke-flow") > 0) throw UsageError("--stroke-flow: a text device takes no commands");
    if (ls.rate_hz > 0)
      throw UsageError("--rate: a text device takes no commands; set its rate on the device");
  }
  std::optional<io::ModbusMap> map;
  if (modbus) {
    try {
      map = io::ModbusMap::load(ls.map.toStdString());
    } catch (const std::exception& e) {
      throw UsageError(std::string("--map: ") + e.what());
    }
  }

  static int argc = 1;
  static char name[] = "hydrocast-cli";
  static char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);

  const std::filesystem::path path = o.str("campaign");
  std::optional<accept::Plan> plan;
  if (o.has("protocol")) {
    try {
      plan = accept::load_plan_file(o.str("protocol"));
    } catch (const accept::PlanError& e) {
      throw UsageError(std::string("--protocol: ") + e.what() + " (acquire runs acceptance plans only)");
    }
  }
  std::optional<CampaignStore> recording;
  if (!plan)
    recording.emplace(std::filesystem::exists(path) ? CampaignStore::open(path)
                                                    : CampaignStore::create(path));
  CampaignStore* store_p = recording ? &*recording : nullptr;
  if (store_p && !store_p->meta("source")) {
    store_p->set_meta("source", "acquired");
    store_p->set_sensors(ls.calibration.annotate(rig::sensor_infos(rig::default_rig())));
  }
  if (store_p) {
    store_p->set_meta("port", where);
    if (modbus) store_p->set_meta("modbus_map", map->name);
    if (text) store_p->set_meta("text_profile", profile->name);
    store_p->set_meta("calibration", ls.calibration.to_json());
  }
  const int64_t before = store_p ? store_p->sample_count() : 0;

  // one settings record, one builder (io::open_link), as the desktop app's data source; the record is
  // remembered once its link is up (for --last, and offered first in the app's source dialog)
  QSettings memory = app_settings();
  const std::unique_ptr<io::Source> source = io::open_link(ls);
  io::Source& link = *source;
  io::remember_when_up(link, ls, memory);
  if (plan) return run_plan_over_link(o, link, *plan, path, where);
  CampaignStore& store = *store_p;
  io::AcquisitionSession session(store, link);
  io::LinkStats stats;
  QString fatal;
  QObject::connect(&link, &io::Source::statsUpdated, [&](const io::LinkStats& s) { stats = s; });
  QObject::connect(&link, &io::Source::errorOccurred, [&](const QString& m) {
    std::fprintf(stderr, "hydrocast-cli acquire: %s\n", m.toUtf8().constData());
  });
  QObject::connect(&link, &io::Source::stateChanged, [&](io::LinkState s, const QString& d) {
    if (s == io::LinkState::failed) {
      fatal = d;
      QTimer::singleShot(0, &app, [&] { app.exit(1); });
    }
  });
  if (modbus && ls.rate_hz > 0) {
    // the rig's sample rate is a holding register: set it once the device answers
    QObject::connect(&link, &io::Source::stateChanged,
                     [&link, r = ls.rate_hz](io::LinkState s, const QString&) {
                       if (s == io::LinkState::streaming) link.send(daq::SetRate{0, r});
                     });
  }
  const double flow = o.num("stroke-flow");
  if (flow > 0) {
    // once streaming: set the flow, and extend cylinder 12 half a second later
    // (the stroke detector wants to see the piston at rest first)
    QObject::connect(&link, &io::Source::stateChanged,
                     [&link, &session, flow](io::LinkState s, const QString&) {
                       if (s != io::LinkState::streaming) return;
                       link.send(daq::SetValve8{0, static_cast<int32_t>(std::lround(flow * 1000))});
                       QTimer::singleShot(500, &link, [&link, &session] {
                         const daq::Frame extend = daq::SetDirectionalValve{0, 7, daq::ValvePosition::extend};
                         link.send(extend);
                         session.note_command(extend);  // the stroke's phases start at the command
                       });
                     });
  }
  const double seconds = o.num("seconds");
  if (seconds > 0) QTimer::singleShot(static_cast<int>(seconds * 1000), &app, [&] { app.exit(0); });
  QElapsedTimer wall;
  wall.start();
  const std::clock_t cpu0 = std::clock();
  link.start();
  int rc = app.exec();
  link.stop();
  QCoreApplication::processEvents();  // the last batches and stats
  QCoreApplication::sendPostedEvents();
  session.finish();
  const double wall_s = wall.nsecsElapsed() * 1e-9;
  const double cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  const int64_t stored = store.sample_count() - before;
  if (!fatal.isEmpty()) return 1;
  const auto& c = session.counts();
  const auto received = static_cast<int64_t>(stats.frames);
  if (o.on("json")) {
    nlohmann::json j = {
        {"received", received},
        {"stored", stored},
        {"lost", received - stored},
        {"bad", stats.bad_checksum + stats.malformed},
        {"bad_checksum", stats.bad_checksum},
        {"malformed", stats.malformed},
        {"gaps", stats.gaps},
        {"missing", stats.missing},
        {"resyncs", stats.resyncs},
        {"reconnects", stats.reconnects},
        {"resets", stats.resets},
        {"strokes", c.strokes},
        {"complete", c.complete},
        {"aborted", c.aborted},
        {"latency_ms", stats.latency_ms},
        {"wire", std::string(io::to_string(ls.wire))},
        {"counts_losses", stats.counts_losses},
        {"polls", stats.polls},
        {"polls_per_s", modbus && wall_s > 0 ? static_cast<double>(stats.polls) / wall_s : 0.0},
        {"samples_per_s", wall_s > 0 ? static_cast<double>(received) / wall_s : 0.0},
        {"timeouts", stats.timeouts},
        {"exceptions", stats.exceptions},
        {"wall_s", wall_s},
        {"cpu_pct", 100.0 * cpu_s / std::max(wall_s, 1e-9)},
        {"campaign", path.string()}};
    std::cout << j.dump() << std::endl;
  } else {
    std::printf("%lld frames received, %lld stored, %llu bad, %llu gaps, %llu reconnects -> %s\n",
                static_cast<long long>(received), static_cast<long long>(stored),
                static_cast<unsigned long long>(stats.bad_checksum + stats.malformed),
                static_cast<unsigned long long>(stats.gaps),
                static_cast<unsigned long long>(stats.reconnects), path.string().c_str());
  }
  return rc;
}

const Register register_acquire("acquire", "record from a DAQ device on a serial port into a campaign file",
                                cmd_acquire);

}  // namespace
}  // namespace hydrocast::cli
#endif
