// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/preferences_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

#include "settings/language.hpp"

namespace hydrocast::ui {

PreferencesDialog::PreferencesDialog(const DisplaySettings& current, QWidget* parent)
    : QDialog(parent), initial_(current) {
  setWindowTitle(tr("Preferences"));
  auto* units = new QGroupBox(tr("Units"), this);
  auto* uf = new QFormLayout(units);
  pressure_ = new QComboBox(units);
  pressure_->addItem(tr("MPa (megapascal)"), unit_key(PressureUnit::mpa));
  pressure_->addItem(tr("bar"), unit_key(PressureUnit::bar));
  pressure_->setCurrentIndex(pressure_->findData(unit_key(current.pressure)));
  flow_ = new QComboBox(units);
  flow_->addItem(tr("L/min (litres per minute)"), unit_key(FlowUnit::l_per_min));
  displacement_ = new QComboBox(units);
  displacement_->addItem(tr("mm (millimetres)"), unit_key(DisplacementUnit::mm));
  uf->addRow(tr("&Pressure:"), pressure_);
  uf->addRow(tr("&Flow:"), flow_);
  uf->addRow(tr("&Displacement:"), displacement_);

  auto* look = new QGroupBox(tr("Appearance"), this);
  auto* lf = new QFormLayout(look);
  language_ = new QComboBox(look);
  language_->addItem(tr("System language"), QStringLiteral("system"));
  for (const LanguageInfo& l : available_languages()) language_->addItem(l.native_name, l.code);
  language_->setCurrentIndex(std::max(0, language_->findData(current.language)));
  theme_ = new QComboBox(look);
  theme_->addItem(tr("Light"), theme_key(Theme::light));
  theme_->addItem(tr("Dark"), theme_key(Theme::dark));
  theme_->setCurrentIndex(theme_->findData(theme_key(current.theme)));
  lf->addRow(tr("&Language:"), language_);
  lf->addRow(tr("&Theme:"), theme_);
  restart_note_ =
      new QLabel(tr("The new language applies to every window when HydroCast is started again."), look);
  restart_note_->setWordWrap(true);
  restart_note_->setVisible(false);
  lf->addRow(restart_note_);
  connect(language_, &QComboBox::currentIndexChanged, this,
          [this] { restart_note_->setVisible(language_->currentData().toString() != initial_.language); });

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* v = new QVBoxLayout(this);
  v->addWidget(units);
  v->addWidget(look);
  v->addStretch(1);
  v->addWidget(buttons);
}

DisplaySettings PreferencesDialog::settings() const {
  DisplaySettings d = initial_;
  d.pressure = pressure_unit_from_key(pressure_->currentData().toString()).value_or(d.pressure);
  d.language = language_->currentData().toString();
  d.theme = theme_from_key(theme_->currentData().toString()).value_or(d.theme);
  return d;
}

}  // namespace hydrocast::ui
