#include "widgets/help.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QFile>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSysInfo>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QtGlobal>

#include "models/event_log_model.hpp"

namespace hydrocast::ui {

namespace {

QString build_text() {
  QString compiler;
#if defined(__clang__)
  compiler = QStringLiteral("clang %1.%2").arg(__clang_major__).arg(__clang_minor__);
#elif defined(__GNUC__)
  compiler = QStringLiteral("g++ %1.%2").arg(__GNUC__).arg(__GNUC_MINOR__);
#endif
  return QStringLiteral("%1, C++%2, Qt %3 at build time")
      .arg(compiler)
      .arg(__cplusplus / 100 % 100)
      .arg(QT_VERSION_STR);
}

struct Library {
  const char* name;
  const char* purpose;
  const char* licence;
};

// The libraries HydroCast links or ships with (README, "Libraries and what each is for").
constexpr Library kLibraries[] = {
    {"Qt 6 (Core, Gui, Widgets, Svg, SerialPort, SerialBus)",
     QT_TRANSLATE_NOOP("hydrocast::ui::Help", "the desktop app, serial and Modbus acquisition, reports"),
     "LGPL-3.0-only or GPL-2.0-or-later"},
    {"Qt Charts", QT_TRANSLATE_NOOP("hydrocast::ui::Help", "the analysis charts (zoom, pan, crosshair)"),
     "GPL-3.0-only"},
    {"Boost.Odeint", QT_TRANSLATE_NOOP("hydrocast::ui::Help", "the rig twin's stiff solver"), "BSL-1.0"},
    {"Eigen", QT_TRANSLATE_NOOP("hydrocast::ui::Help", "networks, trainers, least squares"), "MPL-2.0"},
    {"SQLite", QT_TRANSLATE_NOOP("hydrocast::ui::Help", "the campaign store"), "public domain"},
    {"nlohmann/json", QT_TRANSLATE_NOOP("hydrocast::ui::Help", "rig, protocol, plan and model files"), "MIT"},
};

/// The translation context of the free functions' text.
struct Help {
  Q_DECLARE_TR_FUNCTIONS(hydrocast::ui::Help)
};

void collect(const QMenu* menu, const QString& path, QStringList& out) {
  for (QAction* a : menu->actions()) {
    const QString title = a->text().remove(QLatin1Char('&'));
    if (a->menu()) {
      collect(a->menu(), path + title + QStringLiteral(" › "), out);
      continue;
    }
    if (a->shortcut().isEmpty()) continue;
    out << a->shortcut().toString(QKeySequence::NativeText) + QStringLiteral("\t") + path + title;
  }
}

}  // namespace

QString about_html() {
  QString h = QStringLiteral("<h3>HydroCast %1</h3>").arg(QStringLiteral(HC_VERSION));
  h += QStringLiteral("<p>") +
       Help::tr(
           "Predicts a hydraulic cylinder's displacement one horizon ahead from five rig sensors, and runs "
           "the "
           "cylinder's acceptance tests.") +
       QStringLiteral("</p>");
  h += QStringLiteral("<p>") +
       Help::tr("Licence: GNU General Public License, version 3 or later (GPL-3.0-or-later).") +
       QStringLiteral("</p>");
  h += QStringLiteral("<p>") +
       Help::tr("Build: %1. Running on Qt %2.").arg(build_text(), QString::fromLatin1(qVersion())) +
       QStringLiteral("</p>");
  h += QStringLiteral("<table><tr><th align=left>") + Help::tr("Library") +
       QStringLiteral("</th><th align=left>") + Help::tr("used for") +
       QStringLiteral("</th><th align=left>") + Help::tr("licence") + QStringLiteral("</th></tr>");
  for (const auto& l : kLibraries)
    h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>")
             .arg(QString::fromUtf8(l.name), QCoreApplication::translate("hydrocast::ui::Help", l.purpose),
                  QString::fromUtf8(l.licence));
  h += QStringLiteral("</table>");
  return h;
}

QString problem_report(const EventLogModel& events, int lines) {
  QString r = QStringLiteral("HydroCast %1\n").arg(QStringLiteral(HC_VERSION));
  r += QStringLiteral("build: %1\n").arg(build_text());
  r += QStringLiteral("Qt: %1\n").arg(QString::fromLatin1(qVersion()));
  r += QStringLiteral("platform: %1, kernel %2 %3, %4\n")
           .arg(QSysInfo::prettyProductName(), QSysInfo::kernelType(), QSysInfo::kernelVersion(),
                QSysInfo::currentCpuArchitecture());
  const int n = events.rowCount();
  r += QStringLiteral("event log (last %1 of %2):\n").arg(std::min(n, lines)).arg(n);
  for (int row = std::max(0, n - lines); row < n; ++row) {
    QStringList cells;
    for (int c = 0; c < EventLogModel::kColumnCount; ++c)
      cells << events.data(events.index(row, c), Qt::DisplayRole).toString();
    r += QStringLiteral("  ") + cells.join(QStringLiteral(" | ")) + QLatin1Char('\n');
  }
  return r;
}

QStringList shortcut_lines(const QMainWindow& window) {
  QStringList out;
  for (QAction* a : window.menuBar()->actions())
    if (a->menu()) collect(a->menu(), a->text().remove(QLatin1Char('&')) + QStringLiteral(" › "), out);
  for (QAction* a : window.actions())  // window-wide shortcuts not in a menu (the emergency stop)
    if (!a->shortcut().isEmpty()) {
      const QString line = a->shortcut().toString(QKeySequence::NativeText) + QStringLiteral("\t") +
                           a->text().remove(QLatin1Char('&'));
      bool listed = false;
      for (const auto& l : out)
        listed = listed || l.startsWith(a->shortcut().toString(QKeySequence::NativeText) + '\t');
      if (!listed) out << line;
    }
  // the analysis charts' mouse and keys (plot/chart_view.hpp)
  const QString tab = QStringLiteral("\t");
  out << Help::tr("Wheel") + tab +
             Help::tr("Chart: zoom about the cursor (in Results: click the chart first, or hold Ctrl)")
      << Help::tr("Left drag") + tab + Help::tr("Chart: zoom to the rectangle")
      << Help::tr("Middle drag, Ctrl+left drag, arrow keys") + tab + Help::tr("Chart: pan")
      << Help::tr("Double click, Home") + tab + Help::tr("Chart: back to the whole chart")
      << Help::tr("Click on a legend entry") + tab + Help::tr("Chart: hide or show the series")
      << Help::tr("Right click") + tab + Help::tr("Chart: copy, save as PNG or SVG");
  return out;
}

UserGuideDialog::UserGuideDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("HydroCast user guide"));
  auto* v = new QVBoxLayout(this);
  browser_ = new QTextBrowser(this);
  browser_->setOpenExternalLinks(true);
  QFile f(QStringLiteral(":/docs/user-guide.md"));
  if (f.open(QIODevice::ReadOnly))
    browser_->setMarkdown(QString::fromUtf8(f.readAll()));
  else
    browser_->setPlainText(tr("The user guide is not built into this copy of HydroCast."));
  v->addWidget(browser_);
  resize(760, 640);
}

QString UserGuideDialog::text() const { return browser_->toPlainText(); }

}  // namespace hydrocast::ui
