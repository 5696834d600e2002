// SPDX-License-Identifier: GPL-3.0-or-later
#include "settings/language.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <memory>

namespace hydrocast::ui {

namespace {
struct Installed {
  QString code = QStringLiteral("en");
  std::unique_ptr<QTranslator> app;
  std::unique_ptr<QTranslator> qtbase;
};
Installed& installed() {
  static Installed s;
  return s;
}
}  // namespace

const QList<LanguageInfo>& available_languages() {
  static const QList<LanguageInfo> l = {
      {QStringLiteral("en"), QStringLiteral("English")},
      {QStringLiteral("de"), QStringLiteral("Deutsch")},
      {QStringLiteral("zh_CN"), QStringLiteral("\u7b80\u4f53\u4e2d\u6587")}};
  return l;
}

QString resolve_language(const QString& setting) {
  QString code = setting;
  if (code == QLatin1String("system")) {
    const QLocale sys = QLocale::system();
    if (sys.language() == QLocale::German) return QStringLiteral("de");
    if (sys.language() == QLocale::Chinese && sys.script() != QLocale::TraditionalChineseScript)
      return QStringLiteral("zh_CN");
    return QStringLiteral("en");
  }
  for (const LanguageInfo& l : available_languages())
    if (l.code == code) return code;
  return QStringLiteral("en");
}

bool install_language(const QString& code) {
  Installed& s = installed();
  if (s.app) QCoreApplication::removeTranslator(s.app.get());
  if (s.qtbase) QCoreApplication::removeTranslator(s.qtbase.get());
  s.app.reset();
  s.qtbase.reset();
  s.code = resolve_language(code);
  QLocale loc =
      s.code == QLatin1String("en") ? QLocale(QLocale::English, QLocale::UnitedStates) : QLocale(s.code);
  loc.setNumberOptions(QLocale::OmitGroupSeparator);
  QLocale::setDefault(loc);
  if (s.code == QLatin1String("en")) return true;
  auto qt = std::make_unique<QTranslator>();
  if (qt->load(QStringLiteral("qtbase_") + s.code, QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qt.get());
    s.qtbase = std::move(qt);
  }
  auto app = std::make_unique<QTranslator>();
  if (!app->load(QStringLiteral(":/i18n/hydrocast_") + s.code)) return false;
  QCoreApplication::installTranslator(app.get());
  s.app = std::move(app);
  return true;
}

QString installed_language() { return installed().code; }

bool qtbase_translation_loaded() { return installed().qtbase != nullptr; }

}  // namespace hydrocast::ui
