// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/modbus_rtu_source.hpp"

#include <QDateTime>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QModbusDataUnit>
#include <QModbusReply>
#include <QModbusRtuSerialClient>
#include <QModbusTcpClient>
#include <QSerialPort>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <vector>

#include "daq/modbus_rtu.hpp"
#include "daq/sequence.hpp"
#include "io/link_lifecycle.hpp"

namespace hydrocast::io {

namespace {

QString exception_name(int code) {
  if (code >= 1 && code <= 4) return daq::modbus::describe(static_cast<daq::modbus::Exception>(code));
  return code == 6 ? "server device busy" : "exception";
}

QModbusDataUnit::RegisterType unit_type(RegisterTable t) {
  return t == RegisterTable::input ? QModbusDataUnit::InputRegisters : QModbusDataUnit::HoldingRegisters;
}

/// The line settings and the slave id of the map where the options leave them to it.
ModbusOptions with_map_defaults(ModbusOptions o) {
  if (o.baud <= 0) o.baud = o.map.baud;
  if (o.slave_id <= 0) o.slave_id = o.map.slave_id;
  return o;
}

}  // namespace

/// Lives in the source's thread; owns the Modbus client and its port. Its life (open, identify, lost and
/// reconnected, given up) is run by the one LinkLifecycle.
class ModbusRtuWorker : public SourceWorker, private LinkActions {
  Q_OBJECT
 public:
  explicit ModbusRtuWorker(ModbusOptions opt)
      : opt_(with_map_defaults(std::move(opt))),
        link_(*this, {where(), tcp() ? where() : opt_.port, opt_.reconnect_ms, opt_.identify_timeout_ms},
              this) {
    blocks_ = opt_.map.plan();
    values_.resize(blocks_.size());
    for (std::size_t i = 0; i < blocks_.size(); ++i) values_[i].assign(blocks_[i].count, 0);
  }

 signals:
  void drained();  ///< no request in flight any more (while stopping)

 public slots:
  void begin() override {
    clock_.start();
    poll_timer_ = new QTimer(this);
    poll_timer_->setSingleShot(true);
    poll_timer_->setTimerType(Qt::PreciseTimer);
    connect(poll_timer_, &QTimer::timeout, this, &ModbusRtuWorker::poll);
    tick_ = new QTimer(this);
    tick_->setTimerType(Qt::PreciseTimer);
    connect(tick_, &QTimer::timeout, this, &ModbusRtuWorker::on_tick);
    tick_->start(opt_.tick_ms);
    hb_ = new QTimer(this);
    connect(hb_, &QTimer::timeout, this, [this] {
      const auto it = opt_.map.commands.find("heartbeat");
      if (opt_.heartbeat && it != opt_.map.commands.end() && link_.up())
        write_register("heartbeat", it->second, ++heartbeat_);
    });
    hb_->start(opt_.heartbeat_ms);
    link_.start();
  }

  void end() override {
    // take the answers still on the way: the device counts them as served
    stopping_ = true;
    if (client_ && in_flight_ > 0) {
      QEventLoop loop;
      QTimer::singleShot(opt_.timeout_ms + 50, &loop, &QEventLoop::quit);
      connect(this, &ModbusRtuWorker::drained, &loop, &QEventLoop::quit);
      loop.exec();
    }
    flush_batch();
    link_.stop();  // the client closed; state closed
    for (QTimer* t : {tick_, hb_, poll_timer_})
      if (t) t->stop();
    update_stats(clock_.nsecsElapsed() * 1e-9);
  }

  void send_command(const daq::Frame& f) override {
    const auto w = [&](const char* name, int value) {
      const auto it = opt_.map.commands.find(name);
      if (it == opt_.map.commands.end()) {
        emit_event(last_t_, "info", QString("command %1: the register map has no register for it").arg(name));
        return;
      }
      write_register(name, it->second, static_cast<uint16_t>(value));
    };
    const auto pos = [](daq::ValvePosition p) {
      return p == daq::ValvePosition::extend ? 1 : p == daq::ValvePosition::retract ? 2 : 0;
    };
    std::visit(
        [&](const auto& c) {
          using T = std::decay_t<decltype(c)>;
          if constexpr (std::is_same_v<T, daq::SetRate>) {
            w("rate_hz", static_cast<int>(c.rate_hz));
          } else if constexpr (std::is_same_v<T, daq::Heartbeat>) {
            w("heartbeat", ++heartbeat_);
          } else if constexpr (std::is_same_v<T, daq::SetDirectionalValve>) {
            w(c.valve == 7 ? "valve7" : "valve17", pos(c.position));
          } else if constexpr (std::is_same_v<T, daq::SetRelief25>) {
            w("relief25_kpa", std::clamp(c.kpa, 0, 65535));
          } else if constexpr (std::is_same_v<T, daq::SetRelief23>) {
            w("relief23_kpa", std::clamp(c.kpa, 0, 65535));
          } else if constexpr (std::is_same_v<T, daq::SetShutoff26>) {
            w("shutoff26", c.shut ? 1 : 0);
          } else if constexpr (std::is_same_v<T, daq::SetThrottle9>) {
            w("throttle9_ml_min", std::clamp(c.ml_min, 0, 65535));
          } else if constexpr (std::is_same_v<T, daq::SetValve8>) {
            w("valve8_ml_min", std::clamp(c.ml_min, 0, 65535));
          } else if constexpr (std::is_same_v<T, daq::SetHeater>) {
            w("heater", c.on ? 1 : 0);
          } else if constexpr (std::is_same_v<T, daq::SetHeaterSetpoint>) {
            w("heater_setpoint_cdeg",
              static_cast<uint16_t>(static_cast<int16_t>(std::clamp(c.cdeg, -32768, 32767))));
          } else if constexpr (std::is_same_v<T, daq::ClearSafeState>) {
            w("command", 1);
          } else if constexpr (std::is_same_v<T, daq::EmergencyStop>) {
            w("command", 2);
          }
          // START, STOP, IDENT: a polled device has nothing to start
        },
        f);
  }

 private:
  double now() const { return clock_.nsecsElapsed() * 1e-9; }

  bool tcp() const { return opt_.tcp_port > 0; }
  QString where() const {
    return tcp() ? QString("%1:%2 (Modbus TCP unit %3)").arg(opt_.host).arg(opt_.tcp_port).arg(opt_.slave_id)
                 : QString("%1 (Modbus slave %2)").arg(opt_.port).arg(opt_.slave_id);
  }

  // ---- LinkActions ----
  void open_link() override {
    if (tcp()) {
      client_ = new QModbusTcpClient(this);
      client_->setConnectionParameter(QModbusDevice::NetworkAddressParameter, opt_.host);
      client_->setConnectionParameter(QModbusDevice::NetworkPortParameter, opt_.tcp_port);
      client_->setTimeout(opt_.timeout_ms);
      client_->setNumberOfRetries(0);
      connect(client_, &QModbusDevice::errorOccurred, this, &ModbusRtuWorker::on_device_error);
      // a TCP connection is made asynchronously: the link is open (or not) when the state says so
      connect(client_, &QModbusDevice::stateChanged, this, [this](QModbusDevice::State s) {
        if (!connecting_) return;
        if (s == QModbusDevice::ConnectedState) {
          connecting_ = false;
          connected();
        } else if (s == QModbusDevice::UnconnectedState) {
          connecting_ = false;
          not_opened(client_ ? client_->errorString() : QString("connection refused"));
        }
      });
      connecting_ = true;
      if (!client_->connectDevice()) {
        connecting_ = false;
        not_opened(client_->errorString());
      }
      return;
    }
    client_ = new QModbusRtuSerialClient(this);
    client_->setConnectionParameter(QModbusDevice::SerialPortNameParameter, opt_.port);
    client_->setConnectionParameter(QModbusDevice::SerialBaudRateParameter, opt_.baud);
    client_->setConnectionParameter(QModbusDevice::SerialDataBitsParameter,
                                    opt_.map.data_bits == 7 ? QSerialPort::Data7 : QSerialPort::Data8);
    client_->setConnectionParameter(QModbusDevice::SerialParityParameter,
                                    opt_.map.parity == 'E'   ? QSerialPort::EvenParity
                                    : opt_.map.parity == 'O' ? QSerialPort::OddParity
                                                             : QSerialPort::NoParity);
    client_->setConnectionParameter(QModbusDevice::SerialStopBitsParameter,
                                    opt_.map.stop_bits == 2 ? QSerialPort::TwoStop : QSerialPort::OneStop);
    client_->setTimeout(opt_.timeout_ms);
    client_->setNumberOfRetries(0);
    connect(client_, &QModbusDevice::errorOccurred, this, &ModbusRtuWorker::on_device_error);
    opening_ = true;
    const bool ok = client_->connectDevice();
    opening_ = false;
    if (!ok || client_->state() != QModbusDevice::ConnectedState) {
      not_opened(client_->errorString());
      return;
    }
    connected();
  }

  /// The client could not open the port or connect: given up at the first opening, retried after a loss.
  void not_opened(const QString& err) {
    if (!client_) return;
    client_->disconnect(this);
    client_->deleteLater();
    client_ = nullptr;
    link_.open_failed(err);
  }

  void connected() { link_.opened(); }

  void identify_link() override {
    consecutive_timeouts_ = 0;
    in_flight_ = 0;
    next_poll_s_ = now();
    poll();
  }

  void close_link() override {
    flush_batch();
    close_client();
  }

  QString no_answer_text() const override {
    if (tcp())
      return QString(
                 "%1 does not answer: no valid Modbus TCP reply in %2 ms (%3 timeouts). Check the unit id "
                 "of the register map and that the device serves Modbus on that port")
          .arg(where())
          .arg(opt_.identify_timeout_ms)
          .arg(stats_.timeouts);
    return QString(
               "%1 does not answer: no valid Modbus RTU reply in %2 ms (%3 timeouts at %4 baud). Check the "
               "slave id, baud rate and parity of the register map, and that the device is powered")
        .arg(where())
        .arg(opt_.identify_timeout_ms)
        .arg(stats_.timeouts)
        .arg(opt_.baud);
  }

  void report_state(LinkState s, const QString& detail) override { set_state(s, detail); }
  void report_error(const QString& message) override { emit errorOccurred(message); }
  void report_event(const QString& message) override {
    flush_batch();  // the samples before it were taken before it
    emit_event(last_t_, "link", message);
  }

  void close_client() {
    if (!client_) return;
    poll_timer_->stop();
    client_->disconnect(this);
    client_->disconnectDevice();
    client_->deleteLater();
    client_ = nullptr;
    in_flight_ = 0;
    ++generation_;  // replies still pending belong to a closed client
  }

  void on_device_error(QModbusDevice::Error e) {
    if (opening_ || connecting_ || !client_) return;
    if (e == QModbusDevice::ConnectionError || e == QModbusDevice::ReadError ||
        e == QModbusDevice::WriteError)
      link_.lost(client_->errorString());
  }

  void poll() {
    if (!client_ || in_flight_ > 0) return;
    const double t = now();
    poll_host_t_ = t;
    parts_ok_ = 0;
    in_flight_ = static_cast<int>(blocks_.size());
    const uint64_t gen = generation_;
    for (std::size_t i = 0; i < blocks_.size(); ++i) {
      const ReadBlock& b = blocks_[i];
      QModbusReply* r =
          client_->sendReadRequest(QModbusDataUnit(unit_type(b.table), b.address, b.count), opt_.slave_id);
      if (!r) {
        --in_flight_;
        continue;
      }
      connect(r, &QModbusReply::finished, this, [this, r, i, gen] { on_read(r, i, gen); });
    }
    if (in_flight_ == 0) poll_timer_->start(opt_.reconnect_ms);  // the client took no request: try again
  }

  void schedule_next() {
    if (stopping_) {
      emit drained();
      return;
    }
    if (!client_ || in_flight_ > 0) return;
    if (opt_.poll_hz <= 0) {
      poll();  // the client's own inter-frame delay paces back-to-back polls
      return;
    }
    const double period = 1.0 / opt_.poll_hz;
    next_poll_s_ += period;
    const double t = now();
    if (next_poll_s_ < t - period) next_poll_s_ = t;  // fell behind: do not catch up in a burst
    poll_timer_->start(std::max(0, static_cast<int>(std::lround((next_poll_s_ - t) * 1e3))));
  }

  void on_read(QModbusReply* r, std::size_t i, uint64_t gen) {
    r->deleteLater();
    if (gen != generation_) return;
    for (auto e : r->intermediateErrors())
      if (e == QModbusDevice::ResponseCrcError) ++stats_.bad_checksum;
    const QModbusDevice::Error e = r->error();
    if (e == QModbusDevice::NoError) {
      const QModbusDataUnit u = r->result();
      auto& v = values_[i];
      for (qsizetype k = 0; k < u.valueCount() && k < static_cast<qsizetype>(v.size()); ++k)
        v[static_cast<std::size_t>(k)] = u.value(k);
      ++parts_ok_;
      consecutive_timeouts_ = 0;
    } else if (e == QModbusDevice::ProtocolError) {
      ++stats_.exceptions;
      const int code = static_cast<int>(r->rawResult().exceptionCode());
      const ReadBlock& b = blocks_[i];
      const QString msg = QString(
                              "%1 answers exception %2 (%3) to a read of %4 registers %5..%6: the register "
                              "map does not fit this device")
                              .arg(where())
                              .arg(code)
                              .arg(exception_name(code))
                              .arg(b.table == RegisterTable::input ? "input" : "holding")
                              .arg(b.address)
                              .arg(b.address + b.count - 1);
      if (!link_.ever_up()) {
        link_.give_up(msg);
        return;
      }
      consecutive_timeouts_ = 0;
    } else if (e == QModbusDevice::TimeoutError) {
      ++stats_.timeouts;
      if (++consecutive_timeouts_ >= opt_.lost_after_timeouts && link_.up()) {
        link_.lost(QString("no answer to %1 requests in a row").arg(consecutive_timeouts_));
        return;
      }
    } else if (e == QModbusDevice::ReplyAbortedError) {
      return;
    }
    if (--in_flight_ > 0) return;
    if (parts_ok_ == static_cast<int>(blocks_.size())) on_poll_complete();
    if (link_.phase() == LinkPhase::failed) {
      if (stopping_) emit drained();
      return;
    }
    schedule_next();
  }

  void on_poll_complete() {
    const ModbusMap& m = opt_.map;
    const auto field_regs = [&](const RegisterField& f) -> const uint16_t* {
      for (std::size_t i = 0; i < blocks_.size(); ++i) {
        const ReadBlock& b = blocks_[i];
        if (b.table == f.table && f.address >= b.address && f.address + f.words() <= b.address + b.count)
          return values_[i].data() + (f.address - b.address);
      }
      return nullptr;
    };
    if (!link_.ever_up() && m.identity) {
      const double v = m.identity->field.raw(field_regs(m.identity->field));
      if (v != m.identity->value) {
        link_.give_up(
            QString("%1 is not a %2: register %3 reads %4, the map expects %5")
                .arg(where(), QString::fromStdString(m.name.empty() ? "device of this register map" : m.name))
                .arg(m.identity->field.address)
                .arg(v)
                .arg(m.identity->value));
        return;
      }
    }
    ++stats_.polls;
    link_.identified();  // the first complete answer since the opening: up
    Sample s;
    s.epoch = m.epoch ? static_cast<uint32_t>(m.epoch->raw(field_regs(*m.epoch))) : 0;
    if (m.counter) {
      s.seq = static_cast<uint32_t>(m.counter->raw(field_regs(*m.counter)));
      const daq::SeqObservation o = seq_.observe(s.epoch, s.seq);
      if (o.status == daq::SeqStatus::duplicate || o.status == daq::SeqStatus::backwards)
        return;  // no new sample
      if (o.status == daq::SeqStatus::new_epoch && seq_started_)
        link_.device_reset(QString("device reset: epoch %1").arg(s.epoch));
      seq_started_ = true;
    } else {
      s.seq = own_seq_++;
    }
    const double host_t = poll_host_t_;
    s.t = m.time ? m.time->engineering(field_regs(*m.time)) : host_t;
    for (int c = 0; c < kChannelCount; ++c) {
      const auto& f = m.channels[static_cast<std::size_t>(c)];
      if (!f) continue;
      const auto ch = static_cast<Channel>(c);
      s.measured[ch] = to_si(ch, f->unit, f->engineering(field_regs(*f)));
    }
    opt_.calibration.apply(s);
    last_t_ = s.t;
    ++stats_.frames;
    batch_.samples.push_back(s);
    latency_.add(host_t, s.t, s.epoch);
  }

  void write_register(const char* name, uint16_t address, uint16_t value) {
    if (!client_) return;
    QModbusDataUnit u(QModbusDataUnit::HoldingRegisters, address, 1);
    u.setValue(0, value);
    QModbusReply* r = client_->sendWriteRequest(u, opt_.slave_id);
    if (!r) return;
    const QString what = QString("%1 = %2 (holding register %3)").arg(name).arg(value).arg(address);
    connect(r, &QModbusReply::finished, this, [this, r, what] {
      r->deleteLater();
      if (r->error() == QModbusDevice::ProtocolError) {
        ++stats_.exceptions;
        const int code = static_cast<int>(r->rawResult().exceptionCode());
        const QString why = code == 4 ? "refused (safe state?)" : exception_name(code);
        emit_event(last_t_, "alarm",
                   QString("device refused %1: exception %2, %3").arg(what).arg(code).arg(why));
      } else if (r->error() == QModbusDevice::TimeoutError) {
        ++stats_.timeouts;
      }
    });
  }

  void on_tick() {
    flush_batch();
    const double t = now();
    if (t - last_stats_t_ >= 0.5) update_stats(t);
  }

  void update_stats(double t) {
    const auto& ss = seq_.stats();
    stats_.gaps = ss.gaps;
    stats_.missing = ss.missing;
    stats_.duplicates = ss.duplicates;
    stats_.reconnects = link_.reconnects();
    stats_.resets = link_.resets();
    const double dt = std::max(t - last_stats_t_, 1e-9);
    stats_.frames_per_s = static_cast<double>(stats_.frames - frames_last_) / dt;
    stats_.polls_per_s = static_cast<double>(stats_.polls - polls_last_) / dt;
    stats_.latency_ms = latency_.take_mean_ms();
    frames_last_ = stats_.frames;
    polls_last_ = stats_.polls;
    last_stats_t_ = t;
    emit statsUpdated(stats_);
  }

  ModbusOptions opt_;
  LinkLifecycle link_;
  std::vector<ReadBlock> blocks_;
  std::vector<std::vector<uint16_t>> values_;
  QModbusClient* client_ = nullptr;
  bool connecting_ = false;  ///< a TCP connection under way
  QTimer *tick_ = nullptr, *hb_ = nullptr, *poll_timer_ = nullptr;
  QElapsedTimer clock_;
  daq::SequenceTracker seq_;
  LinkStats stats_;
  bool opening_ = false;
  bool seq_started_ = false, stopping_ = false;
  int in_flight_ = 0, parts_ok_ = 0, consecutive_timeouts_ = 0;
  uint64_t generation_ = 0;
  uint16_t heartbeat_ = 0;
  uint32_t own_seq_ = 0;
  double next_poll_s_ = 0.0, poll_host_t_ = 0.0;
  uint64_t frames_last_ = 0, polls_last_ = 0;
  double last_t_ = kNaN, last_stats_t_ = 0.0;
  ArrivalLatency latency_;
};

ModbusRtuSource::ModbusRtuSource(ModbusOptions opt, QObject* parent)
    : ThreadedSource(parent), opt_(std::move(opt)) {}

ModbusRtuSource::~ModbusRtuSource() { stop(); }

void ModbusRtuSource::start() {
  if (running()) return;
  start_worker(new ModbusRtuWorker(opt_), QStringLiteral("hc-modbus"), QThread::TimeCriticalPriority,
               LinkState::connecting);
}

}  // namespace hydrocast::io

#include "modbus_rtu_source.moc"
