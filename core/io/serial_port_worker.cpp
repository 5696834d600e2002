// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/serial_port_worker.hpp"

namespace hydrocast::io {

SerialPortWorker::SerialPortWorker(PortOptions o)
    : po_(std::move(o)),
      link_(*this, {po_.port, po_.port, po_.reconnect_ms, po_.identify_timeout_ms}, this) {}

void SerialPortWorker::begin() {
  clock_.start();
  tick_ = new QTimer(this);
  tick_->setTimerType(Qt::PreciseTimer);
  connect(tick_, &QTimer::timeout, this, &SerialPortWorker::on_tick);
  tick_->start(po_.tick_ms);
  link_.start();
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
  }
  flush_batch();
  link_.stop();  // the rest of the bytes, the batch, the port closed; state closed
  if (tick_) tick_->stop();
  update_stats(host_now());
}

void SerialPortWorker::open_link() {
  port_ = new QSerialPort(this);
  port_->setPortName(po_.port);
  port_->setBaudRate(po_.baud);
  port_->setReadBufferSize(0);
  if (!port_->open(QIODevice::ReadWrite)) {
    const QString err = port_->errorString();
    delete port_;
    port_ = nullptr;
    link_.open_failed(err);
    return;
  }
  connect(port_, &QSerialPort::readyRead, this, &SerialPortWorker::on_ready_read);
  connect(port_, &QSerialPort::errorOccurred, this, &SerialPortWorker::on_error);
  bytes_at_open_ = bytes_;
  link_.opened();
}

void SerialPortWorker::close_link() {
  on_ready_read();
  flush_batch();
  if (!port_) return;
  port_->disconnect(this);
  port_->close();
  port_->deleteLater();
  port_ = nullptr;
}

void SerialPortWorker::report_event(const QString& message) {
  flush_batch();  // the samples before it were taken before it
  emit_event(last_t_, "link", message);
}

void SerialPortWorker::on_error(QSerialPort::SerialPortError e) {
  if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
  if (e != QSerialPort::ResourceError && e != QSerialPort::ReadError && e != QSerialPort::WriteError) {
    emit errorOccurred(QString("%1: %2").arg(po_.port, port_ ? port_->errorString() : QString()));
    return;
  }
  link_.lost(port_ ? port_->errorString() : QString("link lost"));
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
  stats_.reconnects = link_.reconnects();
  stats_.resets = link_.resets();
  stats_.frames_per_s =
      now > last_stats_t_ ? static_cast<double>(stats_.frames - frames_last_) / (now - last_stats_t_) : 0.0;
  frames_last_ = stats_.frames;
  last_stats_t_ = now;
  emit statsUpdated(stats_);
}

}  // namespace hydrocast::io
