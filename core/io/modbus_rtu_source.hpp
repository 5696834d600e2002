// SPDX-License-Identifier: GPL-3.0-or-later
// Modbus acquisition (docs/modbus.md, docs/acquisition.md): polls a device
// through Qt SerialBus' QModbusRtuSerialClient (RTU on a serial line) or
// QModbusTcpClient (Modbus TCP, an Ethernet I/O module), created and used in a
// worker thread, reading the registers a ModbusMap names and scaling them to
// engineering units and SI. A sample counter in the map gives gaps, repeats
// and device resets (a new epoch); without one every poll is a sample. A
// lost link (ConnectionError or ReadError from the port, or a device that
// stops answering) closes the client and reconnects on a timer, with one
// error per disconnect (link_lifecycle.hpp); a device that gives no valid answer within
// `identify_timeout_ms` of the first opening, or answers but does not fit
// the map, is reported and given up.
#pragma once

#include <QString>
#include <QThread>
#include <atomic>

#include "io/calibration.hpp"
#include "io/modbus_map.hpp"
#include "io/source.hpp"

namespace hydrocast::io {

struct ModbusOptions {
  QString port;                 ///< RTU: device name or path (COM3, /dev/ttyUSB0, a pty)
  QString host;                 ///< TCP: the device's address (name or IP)
  quint16 tcp_port = 0;         ///< > 0: Modbus TCP to host:tcp_port (the serial settings are not used)
  ModbusMap map;                ///< register map; its line settings unless overridden below
  qint32 baud = 0;              ///< 0: the map's
  int slave_id = 0;             ///< 0: the map's
  double poll_hz = 0;           ///< 0: as fast as the link allows (the next poll as soon as an answer is in)
  int timeout_ms = 100;         ///< answer timeout of one request
  int lost_after_timeouts = 4;  ///< consecutive timeouts that count as a lost link
  int identify_timeout_ms = 1500;  ///< no valid answer this long after the first opening: give up
  int reconnect_ms = 200;
  int tick_ms = 20;        ///< batch period towards the receiver
  int heartbeat_ms = 250;  ///< heartbeat register write period (when the map has one)
  bool heartbeat = true;
  Calibration calibration;
};

class ModbusRtuWorker;

class ModbusRtuSource : public ThreadedSource {
  Q_OBJECT
 public:
  explicit ModbusRtuSource(ModbusOptions opt, QObject* parent = nullptr);
  ~ModbusRtuSource() override;
  /// stop() closes the client and ends the worker thread; batches still
  /// pending are delivered before stateChanged(closed). Operator commands
  /// (send) become holding-register writes through the map's `commands`
  /// (START, STOP and IDENT have no register: the device is polled).
  void start() override;

 private:
  ModbusOptions opt_;
};

}  // namespace hydrocast::io
