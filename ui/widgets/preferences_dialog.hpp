// SPDX-License-Identifier: GPL-3.0-or-later
// Edit -> Preferences: units (pressure in MPa or bar; flow in L/min and
// displacement in mm), the language and the theme. Units and theme apply at
// once; the language applies to the whole window when HydroCast next starts.
#pragma once

#include <QDialog>

#include "settings/app_settings.hpp"

class QComboBox;
class QLabel;

namespace hydrocast::ui {

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(const DisplaySettings& current, QWidget* parent = nullptr);
  DisplaySettings settings() const;

  QComboBox* pressureBox() const { return pressure_; }
  QComboBox* languageBox() const { return language_; }
  QComboBox* themeBox() const { return theme_; }

 private:
  DisplaySettings initial_;
  QComboBox* pressure_ = nullptr;
  QComboBox* flow_ = nullptr;
  QComboBox* displacement_ = nullptr;
  QComboBox* language_ = nullptr;
  QComboBox* theme_ = nullptr;
  QLabel* restart_note_ = nullptr;
};

}  // namespace hydrocast::ui
