// SPDX-License-Identifier: GPL-3.0-or-later
// The real main window under Xvfb (a real X server), driven with mouse and
// key events as a person would: open the wizard from the toolbar, tick the
// checklists of steps 1-3 by clicking, press Next, edit the matrix by typing.
#include <QApplication>
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include "test_support.hpp"
#include "widgets/experiment_wizard.hpp"
#include "widgets/main_window.hpp"

using namespace hydrocast::ui;

class TestWizardXvfb : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::init_test_app();
    QSettings().clear();
  }
  void personWalksFirstPages() {
    QVERIFY2(QGuiApplication::platformName() == "xcb", qPrintable(QGuiApplication::platformName()));
    QTemporaryDir dir;
    MainWindow w;
    w.resize(1300, 850);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.newCampaign(dir.filePath("x.hcdb")));
    // the toolbar's wizard button
    QToolButton* open = nullptr;
    for (auto* b : w.findChildren<QToolButton*>())
      if (b->text().contains("wizard", Qt::CaseInsensitive)) open = b;
    QVERIFY(open);
    QTest::mouseClick(open, Qt::LeftButton);
    QTRY_VERIFY(w.wizard() != nullptr);
    ExperimentWizard* wiz = w.wizard();
    QVERIFY(QTest::qWaitForWindowExposed(wiz));
    for (int step = 1; step <= 3; ++step) {
      QCOMPARE(wiz->currentId(), step - 1);
      QWidget* next = wiz->button(QWizard::NextButton);
      QVERIFY(!next->isEnabled());
      const auto boxes = wiz->checklist(step)->boxes();
      for (QCheckBox* b : boxes) {
        QTest::mouseClick(b, Qt::LeftButton, {}, QPoint(8, b->height() / 2));
        QTRY_VERIFY(b->isChecked());
      }
      QTRY_VERIFY(next->isEnabled());
      QTest::mouseClick(next, Qt::LeftButton);
      QTRY_COMPARE(wiz->currentId(), step);
    }
    // the matrix page by keyboard: select all, type a reduced axis
    MatrixPage* m = wiz->matrixPage();
    QLineEdit* loads = m->loadsEdit();
    QTest::mouseClick(loads, Qt::LeftButton);
    QTest::keyClick(loads, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(loads, "2:0.5:3");
    QCOMPARE(loads->text(), QString("2:0.5:3"));
    QTRY_VERIFY(m->countLabel()->text().contains("3 loads"));
    QTest::keyClick(loads, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(loads, "2, x");
    QTRY_VERIFY(!wiz->button(QWizard::NextButton)->isEnabled());  // a typo blocks the run
    QTest::keyClick(loads, Qt::Key_Backspace);
    QTest::keyClicks(loads, "4");
    QTRY_VERIFY(wiz->button(QWizard::NextButton)->isEnabled());
    QVERIFY(m->countLabel()->text().contains("2 loads"));
    // Back goes back to step 3 with its ticks kept
    QTest::mouseClick(wiz->button(QWizard::BackButton), Qt::LeftButton);
    QTRY_COMPARE(wiz->currentId(), 2);
    QVERIFY(wiz->checklist(3)->isComplete());
    wiz->close();
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  TestWizardXvfb t;
  return QTest::qExec(&t, argc, argv);
}

#include "test_wizard_xvfb.moc"
