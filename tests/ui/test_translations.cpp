// SPDX-License-Identifier: GPL-3.0-or-later
// The translations against the sources: lupdate run on ui/ and app/gui into
// a copy of each committed .ts must find nothing new (a string without a
// translation) and nothing vanished that the committed file still lists as
// live; the committed files must have no unfinished or empty translation,
// keep every placeholder and accelerator, and not copy the English text
// except for units, names and numbers (and translations/identical-ok.txt).
#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include "../support/source_dir.hpp"
#include "ts_file.hpp"

using hydrocast::ui::test::read_ts;
using hydrocast::ui::test::TsFile;
using hydrocast::ui::test::TsMessage;

namespace {

const QStringList kLanguages = {QStringLiteral("de"), QStringLiteral("zh_CN")};

QString ts_path(const QString& lang) {
  return (QString::fromStdString(hctest::source_dir()) + QStringLiteral("/translations/hydrocast_%1.ts"))
      .arg(lang);
}

// %1..%99, %n, %v, %m (QProgressBar), sorted
QStringList placeholders(const QString& s) {
  static const QRegularExpression re(QStringLiteral("%(\\d{1,2}|[nvm])"));
  QStringList l;
  for (auto it = re.globalMatch(s); it.hasNext();) l << it.next().captured(0);
  l.sort();
  return l;
}

int accelerators(const QString& s) {
  QString t = s;
  t.remove(QStringLiteral("&&"));
  return static_cast<int>(t.count(QLatin1Char('&')));
}

// What is left of a text without placeholders, units, names, numbers and punctuation.
QString words_left(QString s) {
  static const QRegularExpression ph(QStringLiteral("%(\\d{1,2}|[nvm])"));
  // units, names of formats and programs, channel symbols
  static const QRegularExpression tokens(
      QStringLiteral("\\b(HydroCast|MPa|bar|L/min|mm|ms|s|h|min|Hz|Bd|kB|UTC|Modbus|RTU|DAQ|F12|pn|pr|Qs|T|x|"
                     "hcdb|PDF|HTML|CSV|JSON|C99|csv|pdf|html|json)\\b"));
  s.remove(ph);
  s.remove(QStringLiteral("\u00b0C"));
  s.remove(tokens);
  s.remove(QRegularExpression(QStringLiteral("[\\d\\s\\p{P}\\p{S}]")));
  return s;
}

QSet<QString> identical_ok(const QString& lang) {
  QSet<QString> ok;
  QFile f(QString::fromStdString(hctest::source_dir()) + QStringLiteral("/translations/identical-ok.txt"));
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return ok;
  while (!f.atEnd()) {
    const QString line = QString::fromUtf8(f.readLine()).trimmed();
    if (line.isEmpty() || line.startsWith(QLatin1Char('#'))) continue;
    const qsizetype tab = line.indexOf(QLatin1Char('\t'));
    if (tab > 0 && line.left(tab) == lang) ok.insert(line.mid(tab + 1));
  }
  return ok;
}

}  // namespace

class TestTranslations : public QObject {
  Q_OBJECT
 private slots:
  void allowListRule() {
    // the rule itself: units, names and numbers may stay, words may not
    QVERIFY(words_left(QStringLiteral("HydroCast \u2013 %1")).isEmpty());
    QVERIFY(words_left(QStringLiteral("%1 h %2 min")).isEmpty());
    QVERIFY(words_left(QStringLiteral("PDF (*.pdf);;HTML (*.html)")).isEmpty());
    QVERIFY(words_left(QStringLiteral("Oil (\u00b0C)")) == QStringLiteral("Oil"));
    QVERIFY(!words_left(QStringLiteral("Limits OK")).isEmpty());
    QCOMPARE(placeholders(QStringLiteral("%2 of %1, %v/%m")), (QStringList{"%1", "%2", "%m", "%v"}));
    QCOMPARE(accelerators(QStringLiteral("&Save && quit")), 1);
  }

  void committedFilesAreComplete_data() {
    QTest::addColumn<QString>("lang");
    for (const QString& l : kLanguages) QTest::newRow(qPrintable(l)) << l;
  }
  void committedFilesAreComplete() {
    QFETCH(QString, lang);
    const TsFile ts = read_ts(ts_path(lang));
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QCOMPARE(ts.language, lang);
    const QSet<QString> ok = identical_ok(lang);
    QStringList problems;
    int active = 0, vanished = 0;
    for (const TsMessage& m : ts.messages) {
      if (!m.active()) {
        ++vanished;
        continue;
      }
      ++active;
      const QString where = m.context + QStringLiteral(" \"") + m.source + QStringLiteral("\"");
      if (m.type == QLatin1String("unfinished")) problems << QStringLiteral("unfinished: ") + where;
      if (m.translation.trimmed().isEmpty()) problems << QStringLiteral("empty: ") + where;
      if (m.translation == m.source && !words_left(m.source).isEmpty() && !ok.contains(m.source))
        problems << QStringLiteral("same as the English text: ") + where;
      if (placeholders(m.translation) != placeholders(m.source))
        problems << QStringLiteral("placeholders differ: ") + where + QStringLiteral(" -> ") + m.translation;
      if (accelerators(m.source) != accelerators(m.translation))
        problems << QStringLiteral("accelerator (&) missing or extra: ") + where;
    }
    qInfo("%s: %d strings translated, %d vanished (kept marked)", qPrintable(lang), active, vanished);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
    QVERIFY(active > 100);
  }

  void sourcesHaveNothingNewOrVanished_data() { committedFilesAreComplete_data(); }
  void sourcesHaveNothingNewOrVanished() {
    QFETCH(QString, lang);
    QTemporaryDir dir;
    const QString tmp = dir.filePath(QStringLiteral("check_%1.ts").arg(lang));
    QVERIFY(QFile::copy(ts_path(lang), tmp));
    QFile::setPermissions(tmp, QFile::ReadOwner | QFile::WriteOwner);
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    // the options of the update_translations target (ui/CMakeLists.txt)
    p.start(QStringLiteral(HC_LUPDATE),
            {QStringLiteral("-locations"), QStringLiteral("none"), QStringLiteral("-recursive"),
             QString::fromStdString(hctest::source_dir()) + QStringLiteral("/ui"),
             QString::fromStdString(hctest::source_dir()) + QStringLiteral("/app/gui"), QStringLiteral("-ts"),
             tmp});
    QVERIFY2(p.waitForFinished(120000), "lupdate did not finish");
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, p.readAll().constData());
    const TsFile committed = read_ts(ts_path(lang));
    const TsFile fresh = read_ts(tmp);
    QVERIFY2(fresh.error.isEmpty(), qPrintable(fresh.error));
    QStringList problems;
    for (const TsMessage& m : fresh.messages) {
      const QString where = m.context + QStringLiteral(" \"") + m.source + QStringLiteral("\"");
      const bool in_committed = !committed.find(m.context, m.source).isNull();
      if (m.active() && m.type == QLatin1String("unfinished"))
        problems << QStringLiteral("no translation (new in the sources): ") + where;
      if (!m.active() && in_committed)
        problems << QStringLiteral("gone from the sources but live in the .ts: ") + where;
    }
    QVERIFY2(problems.isEmpty(),
             qPrintable(QStringLiteral("run `cmake --build BUILD --target update_translations` and translate "
                                       "(docs/gui.md, Translations):\n") +
                        problems.join(QLatin1Char('\n'))));
  }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "test_translations.moc"
