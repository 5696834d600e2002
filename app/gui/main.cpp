// SPDX-License-Identifier: GPL-3.0-or-later
// hydrocast: the desktop application (composition root of the GUI): the
// settings' theme and language are applied before the main window is built.
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <cstdio>
#include <cstring>

#include "settings/app_settings.hpp"
#include "settings/language.hpp"
#include "settings/theme.hpp"
#include "widgets/main_window.hpp"
#include "widgets/resources.hpp"

namespace {
const char* kUsage =
    "usage: hydrocast [--version] [--language en|de|zh_CN] [--theme light|dark] [--no-reopen] "
    "[--quit-after-show]\n"
    "  --language, --theme   for this start only (Edit > Preferences stores them)\n"
    "  --no-reopen           do not open the campaign used last\n";
}

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("hydrocast %s\n", HC_VERSION);
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("%s", kUsage);
      return 0;
    }
  }
  QElapsedTimer clock;
  clock.start();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("HydroCast"));
  QApplication::setApplicationName(QStringLiteral("hydrocast"));
  QApplication::setApplicationVersion(QStringLiteral(HC_VERSION));
  hydrocast::ui::init_resources();
  hydrocast::ui::DisplaySettings display = hydrocast::ui::AppSettings().display();
  bool quit_after_show = false, reopen = true;
  const QStringList args = QApplication::arguments();
  for (qsizetype i = 1; i < args.size(); ++i) {
    const QString& a = args[i];
    if (a == QLatin1String("--quit-after-show")) {
      quit_after_show = true;
    } else if (a == QLatin1String("--no-reopen")) {
      reopen = false;
    } else if (a == QLatin1String("--language") || a == QLatin1String("--theme")) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "hydrocast: %s needs a value\n%s", qPrintable(a), kUsage);
        return 2;
      }
      const QString v = args[++i];
      if (a == QLatin1String("--theme")) {
        const auto t = hydrocast::ui::theme_from_key(v);
        if (!t) {
          std::fprintf(stderr, "hydrocast: --theme %s: not light or dark\n", qPrintable(v));
          return 2;
        }
        display.theme = *t;
      } else {
        bool known = false;
        for (const auto& l : hydrocast::ui::available_languages()) known = known || l.code == v;
        if (!known) {
          std::fprintf(stderr, "hydrocast: --language %s: not one of en, de, zh_CN\n", qPrintable(v));
          return 2;
        }
        display.language = v;
      }
    } else {
      std::fprintf(stderr, "hydrocast: unknown option %s\n%s", qPrintable(a), kUsage);
      return 2;
    }
  }
  hydrocast::ui::apply_theme(display.theme);
  if (!hydrocast::ui::install_language(display.language))
    std::fprintf(stderr, "hydrocast: the %s translation is not in this build; the texts stay in English\n",
                 qPrintable(hydrocast::ui::installed_language()));
  hydrocast::ui::MainWindow w;
  w.show();
  if (reopen) w.reopenLastCampaign();  // the last campaign (and, from the settings, the last model) again
  if (quit_after_show) {
    QTimer::singleShot(0, &app, [&] {
      std::printf("main window shown in %lld ms\n", static_cast<long long>(clock.elapsed()));
      std::fflush(stdout);
      app.quit();
    });
  }
  return app.exec();
}
