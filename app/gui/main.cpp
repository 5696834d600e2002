// hydrocast: the desktop application (composition root of the GUI).
#include <QApplication>
#include <QElapsedTimer>
#include <QTimer>
#include <cstdio>
#include <cstring>

#include "widgets/main_window.hpp"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("hydrocast %s\n", HC_VERSION);
      return 0;
    }
  }
  QElapsedTimer clock;
  clock.start();
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("HydroCast"));
  QApplication::setApplicationName(QStringLiteral("hydrocast"));
  QApplication::setApplicationVersion(QStringLiteral(HC_VERSION));
  bool quit_after_show = false;
  for (const QString& a : QApplication::arguments())
    if (a == QLatin1String("--quit-after-show")) quit_after_show = true;
  hydrocast::ui::MainWindow w;
  w.show();
  if (quit_after_show) {
    QTimer::singleShot(0, &app, [&] {
      std::printf("main window shown in %lld ms\n", static_cast<long long>(clock.elapsed()));
      std::fflush(stdout);
      app.quit();
    });
  }
  return app.exec();
}
