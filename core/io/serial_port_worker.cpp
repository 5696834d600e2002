// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/serial_port_worker.hpp"

namespace hydrocast::io {

void SerialPortWorker::begin() {
  clock_.start();
  reconnect_ = new QTimer(this);
  reconnect_->setSingleShot(true);
  connect(reconnect_, &QTimer::timeout, this, &SerialPortWorker::open_port);
  tick_ = new QTimer(this);
  tick_->setTimerType(Qt::PreciseTimer);
  connect(tick_, &QTimer::timeout, this, &SerialPortWorker::on_tick);
  tick_->start(po_.tick_ms);
  identify_ = new QTimer(this);
  identify_->setSingleShot(true);
  connect(identify_, &QTimer::timeout, this, &SerialPortWorker::on_identify_timeout);
  open_port();
}

void SerialPortWorker::end() {
  if (port_) {
    on_end();
    port_->flush();
    port_->waitForBytesWritten(100);
    // take what is still in flight (for at most 300 ms: a device that keeps printing never goes quiet)
    QElapsedTimer drain;
    drain.start();
    while (drain.elapsed() < 300 && port_->waitForReadyRead(50)) on_ready_read();
    on_ready_read();
  }
  flush_batch();
  close_port();
  if (tick_) tick_->stop();
  if (reconnect_) reconnect_->stop();
  if (identify_) identify_->stop();
  set_state(LinkState::closed, {});
  update_stats(host_now());
}

void SerialPortWorker::open_port() {
  if (state_ == LinkState::failed) return;
  port_ = new QSerialPort(this);
  port_->setPortName(po_.port);
  port_->setBaudRate(po_.baud);
  port_->setReadBufferSize(0);
  if (!port_->open(QIODevice::ReadWrite)) {
    const QString err = port_->errorString();
    delete port_;
    port_ = nullptr;
    if (!ever_open_ && !lost_) {
      set_state(LinkState::failed, err);
      emit errorOccurred(QString("cannot open %1: %2").arg(po_.port, err));
      return;
    }
    set_state(LinkState::lost, err);
    reconnect_->start(po_.reconnect_ms);
    return;
  }
  connect(port_, &QSerialPort::readyRead, this, &SerialPortWorker::on_ready_read);
  connect(port_, &QSerialPort::errorOccurred, this, &SerialPortWorker::on_error);
  bytes_at_open_ = bytes_;
  got_valid_ = false;
  if (lost_) {
    ++stats_.reconnects;
    emit_event(last_t_, "link", QString("link to %1 restored").arg(po_.port));
    lost_ = false;
  }
  ever_open_ = true;
  set_state(LinkState::identifying, po_.port);
  on_open();
  identify_->start(po_.identify_timeout_ms);
}

void SerialPortWorker::close_port() {
  if (!port_) return;
  port_->disconnect(this);
  port_->close();
  port_->deleteLater();
  port_ = nullptr;
}

void SerialPortWorker::on_error(QSerialPort::SerialPortError e) {
  if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
  if (e != QSerialPort::ResourceError && e != QSerialPort::ReadError && e != QSerialPort::WriteError) {
    emit errorOccurred(QString("%1: %2").arg(po_.port, port_ ? port_->errorString() : QString()));
    return;
  }
  lose_link(port_ ? port_->errorString() : QString("link lost"));
}

void SerialPortWorker::lose_link(const QString& why) {
  on_ready_read();
  flush_batch();
  close_port();
  identify_->stop();
  if (!lost_) {  // one error per disconnect
    lost_ = true;
    emit errorOccurred(QString("link to %1 lost: %2").arg(po_.port, why));
    emit_event(last_t_, "link", QString("link to %1 lost: %2").arg(po_.port, why));
  }
  set_state(LinkState::lost, why);
  reconnect_->start(po_.reconnect_ms);
}

void SerialPortWorker::on_identify_timeout() {
  if (got_valid_ || !port_) return;
  const QString msg = no_valid_data(bytes_ - bytes_at_open_);
  close_port();
  set_state(LinkState::failed, msg);
  emit errorOccurred(msg);
}

void SerialPortWorker::got_valid() {
  if (got_valid_) return;
  got_valid_ = true;
  identify_->stop();
  set_state(LinkState::streaming, po_.port);
}

void SerialPortWorker::write_bytes(const char* data, qint64 n) {
  if (port_) port_->write(data, n);
}

void SerialPortWorker::on_ready_read() {
  if (!port_) return;
  const QByteArray data = port_->readAll();
  if (data.isEmpty()) return;
  bytes_ += static_cast<uint64_t>(data.size());
  on_data(data, host_now());
}

void SerialPortWorker::on_tick() {
  flush_batch();
  const double now = host_now();
  if (now - last_stats_t_ >= 0.5) update_stats(now);
}

void SerialPortWorker::update_stats(double now) {
  fill_stats(stats_);
  stats_.bytes = bytes_;
  stats_.frames_per_s =
      now > last_stats_t_ ? static_cast<double>(stats_.frames - frames_last_) / (now - last_stats_t_) : 0.0;
  frames_last_ = stats_.frames;
  last_stats_t_ = now;
  emit statsUpdated(stats_);
}

}  // namespace hydrocast::io
