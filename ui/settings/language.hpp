// SPDX-License-Identifier: GPL-3.0-or-later
// The user interface language: English (the source texts), Deutsch and
// 简体中文. Installs HydroCast's compiled catalogue from the resources
// (:/i18n/hydrocast_<code>.qm) and qtbase's own one when the system has it.
#pragma once

#include <QList>
#include <QString>

namespace hydrocast::ui {

struct LanguageInfo {
  QString code;         ///< "en", "de", "zh_CN": the stable string in the settings
  QString native_name;  ///< "English", "Deutsch", "简体中文"
};

/// The languages HydroCast ships, English first.
const QList<LanguageInfo>& available_languages();

/// The language to use for a setting: "system" picks the system locale's
/// language when HydroCast has it and English otherwise; an unknown code
/// gives English.
QString resolve_language(const QString& setting);

/// Replaces the installed translators by those of `code` ("en" removes
/// them) and sets the default locale (digits, decimal separator). Returns
/// false when HydroCast's catalogue for the language is not in the resources.
bool install_language(const QString& code);

/// The language last installed ("en" before any).
QString installed_language();

/// Whether qtbase's own catalogue was found for the installed language.
bool qtbase_translation_loaded();

}  // namespace hydrocast::ui
