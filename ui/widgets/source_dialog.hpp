// SPDX-License-Identifier: GPL-3.0-or-later
// Choosing the data source and its settings: the built-in simulated rig
// (default), a serial port from the listed ports (or typed by name, as for a
// pseudo-terminal), Modbus RTU, or a file replay.
#pragma once

#include <QDialog>

#include "settings/app_settings.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;
class QStackedWidget;

namespace hydrocast::ui {

class SourceDialog : public QDialog {
  Q_OBJECT
 public:
  explicit SourceDialog(const SourceSettings& current, QWidget* parent = nullptr);
  SourceSettings settings() const;

 private:
  QComboBox* kind_;
  QStackedWidget* pages_;
  QDoubleSpinBox* speed_;
  QComboBox* serial_port_;
  QComboBox* serial_baud_;
  QComboBox* modbus_port_;
  QComboBox* modbus_baud_;
  QSpinBox* modbus_unit_;
  QComboBox* modbus_map_;
  QLineEdit* replay_file_;
  QComboBox* text_port_;
  QComboBox* text_baud_;
  QLineEdit* text_profile_;
  QLineEdit* tcp_host_;
  QSpinBox* tcp_port_;
  QSpinBox* tcp_unit_;
  QComboBox* tcp_map_;
};

}  // namespace hydrocast::ui
