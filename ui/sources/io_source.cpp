// SPDX-License-Identifier: GPL-3.0-or-later
#include "sources/io_source.hpp"

#include "io/modbus_rtu_source.hpp"
#include "io/serial_line_source.hpp"
#include "rig/campaign_runner.hpp"

namespace hydrocast::ui {

std::optional<io::LinkSettings> link_of(const SourceSettings& s) {
  io::LinkSettings l;
  if (s.kind == QLatin1String("serial") && !s.serial_port.isEmpty()) {
    l.wire = io::Wire::line;
    l.port = s.serial_port;
    l.baud = s.serial_baud;
  } else if (s.kind == QLatin1String("modbus-rtu") && !s.modbus_port.isEmpty()) {
    l.wire = io::Wire::modbus_rtu;
    l.port = s.modbus_port;
    l.baud = s.modbus_baud;
    l.unit = s.modbus_unit;
    l.map = s.modbus_map;
  } else if (s.kind == QLatin1String("modbus-tcp") && !s.modbus_tcp_host.isEmpty()) {
    l.wire = io::Wire::modbus_tcp;
    l.host = s.modbus_tcp_host;
    l.tcp_port = static_cast<quint16>(s.modbus_tcp_port);
    l.unit = s.modbus_tcp_unit;
    l.map = s.modbus_tcp_map;
  } else if (s.kind == QLatin1String("text") && !s.text_port.isEmpty()) {
    l.wire = io::Wire::text;
    l.port = s.text_port;
    l.baud = s.text_baud;
    l.profile = s.text_profile;
  } else {
    return std::nullopt;
  }
  return l;
}

SourceSettings source_of(const io::LinkSettings& l, SourceSettings base) {
  SourceSettings& s = base;
  switch (l.wire) {
    case io::Wire::line:
      s.kind = QStringLiteral("serial");
      s.serial_port = l.port;
      if (l.baud > 0) s.serial_baud = l.baud;
      break;
    case io::Wire::modbus_rtu:
      s.kind = QStringLiteral("modbus-rtu");
      s.modbus_port = l.port;
      if (l.baud > 0) s.modbus_baud = l.baud;
      if (l.unit > 0) s.modbus_unit = l.unit;
      s.modbus_map = l.map;
      break;
    case io::Wire::modbus_tcp:
      s.kind = QStringLiteral("modbus-tcp");
      s.modbus_tcp_host = l.host;
      s.modbus_tcp_port = l.tcp_port;
      s.modbus_tcp_unit = l.unit;
      s.modbus_tcp_map = l.map;
      break;
    case io::Wire::text:
      s.kind = QStringLiteral("text");
      s.text_port = l.port;
      if (l.baud > 0) s.text_baud = l.baud;
      s.text_profile = l.profile;
      break;
  }
  return s;
}

SourceSettings initial_source(const AppSettings& a) {
  if (a.hasSource()) return a.source();
  if (const auto last = a.lastWorkingLink()) return source_of(*last, a.source());
  return a.source();
}

QString source_name(const SourceSettings& s) {
  if (s.kind == QLatin1String("serial"))
    return IoSource::tr("Serial %1, %2 Bd").arg(s.serial_port).arg(s.serial_baud);
  if (s.kind == QLatin1String("modbus-rtu"))
    return IoSource::tr("Modbus RTU %1, %2 Bd, unit %3")
        .arg(s.modbus_port)
        .arg(s.modbus_baud)
        .arg(s.modbus_unit);
  if (s.kind == QLatin1String("modbus-tcp"))
    return IoSource::tr("Modbus TCP %1:%2").arg(s.modbus_tcp_host).arg(s.modbus_tcp_port);
  if (s.kind == QLatin1String("text"))
    return IoSource::tr("Text stream %1, %2 Bd").arg(s.text_port).arg(s.text_baud);
  return s.kind;
}

std::unique_ptr<IoSource> simulated_rig(const io::SimulatedOptions& o) {
  auto src = std::make_unique<io::SimulatedSource>(o);
  const rig::Setpoints initial = src->setpoints();
  const QString name = IoSource::tr("Simulated rig (%1, %2 Hz, %3x)")
                           .arg(QString::fromStdString(o.rig.id))
                           .arg(o.sample_rate)
                           .arg(o.speed);
  return std::make_unique<IoSource>(std::move(src), name, true, nullptr, initial);
}

io::SimulatedSource* simulated(IoSource* s) {
  return s ? qobject_cast<io::SimulatedSource*>(&s->source()) : nullptr;
}

IoSource::IoSource(std::unique_ptr<io::Source> source, QString name, bool commandable, QObject* parent,
                   const rig::Setpoints& initial)
    : QObject(parent), src_(std::move(source)), name_(std::move(name)), commandable_(commandable) {
  commands_.set_last(initial);
  src_->setParent(nullptr);
  connect(src_.get(), &io::Source::samplesReady, this, &IoSource::onBatch);
  connect(src_.get(), &io::Source::statsUpdated, this, &IoSource::onStats);
  connect(src_.get(), &io::Source::stateChanged, this, &IoSource::onState);
  connect(src_.get(), &io::Source::errorOccurred, this, [this](const QString& msg) {
    // one error per disconnect, and one when the transport gives up
    const bool was_up = health_.up;
    health_.up = false;
    health_.reason = msg;
    if (was_up || src_->state() == io::LinkState::failed) emit linkChanged(false, msg);
    emit healthChanged(health_);
  });
}

IoSource::~IoSource() {
  if (src_) src_->stop();
}

void IoSource::start() { src_->start(); }
void IoSource::stop() { src_->stop(); }

void IoSource::onBatch(const io::SampleBatch& b) { emit samplesReady(b); }

void IoSource::onStats(const io::LinkStats& s) {
  health_.stats = s;
  emit healthChanged(health_);
}

void IoSource::onState(io::LinkState s, const QString& detail) {
  // linkChanged marks the transitions of a link that was up: lost, and back
  const bool up = s == io::LinkState::streaming;
  const bool was_up = health_.up;
  health_.up = up;
  if (!up) health_.reason = detail.isEmpty() ? QString::fromLatin1(io::to_string(s)) : detail;
  if (up) health_.reason.clear();
  if (up != was_up && (up || s != io::LinkState::closed)) emit linkChanged(up, health_.reason);
  emit healthChanged(health_);
  // a device that comes back (or was reset) gets the operator's settings again
  if (up && !was_up && commandable_ && commands_.sent_any()) {
    commands_.reset();
    command(commands_.last());
  }
}

void IoSource::command(const rig::Setpoints& s) {
  if (!commandable_) return;
  for (const daq::Frame& f : commands_.frames(s)) src_->send(f);
}

void IoSource::emergencyStop() {
  src_->send(daq::EmergencyStop{});
  commands_.device_safe();
}

void IoSource::clearEmergency() { src_->send(daq::ClearSafeState{}); }

}  // namespace hydrocast::ui
