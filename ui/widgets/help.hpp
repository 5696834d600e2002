// The Help menu's contents (docs/user-guide.md, "Help"): the user guide shown
// in the app, the keyboard shortcuts of a window's menus, the About text
// (version, build, Qt, the libraries and their licences) and the problem
// report copied to the clipboard.
#pragma once

#include <QDialog>
#include <QString>

class QMainWindow;
class QTextBrowser;

namespace hydrocast::ui {

class EventLogModel;

/// The About text (HTML): HydroCast's version and licence, the build, the Qt version it runs on, and each
/// library with what it is for and its licence.
QString about_html();
/// Plain text for a bug report: version, build, Qt, platform, and the last `lines` entries of the event log.
QString problem_report(const EventLogModel& events, int lines = 20);
/// "Ctrl+O  Campaign › Open campaign…" lines: every action of the window's menus that has a shortcut.
QStringList shortcut_lines(const QMainWindow& window);

/// The user guide (docs/user-guide.md, built into the app) in a text browser.
class UserGuideDialog : public QDialog {
  Q_OBJECT
 public:
  explicit UserGuideDialog(QWidget* parent = nullptr);
  QString text() const;

 private:
  QTextBrowser* browser_;
};

}  // namespace hydrocast::ui
