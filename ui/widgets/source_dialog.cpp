// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/source_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>

#include "io/ports.hpp"
#include "io/text_profile.hpp"

namespace hydrocast::ui {

namespace {
const char* const kKinds[] = {"simulated", "serial", "modbus-rtu", "replay", "text", "modbus-tcp"};
constexpr int kKindCount = 6;
constexpr int kTextKind = 4;

QComboBox* port_box(QWidget* parent, const QString& current) {
  auto* b = new QComboBox(parent);
  b->setEditable(true);  // pseudo-terminals are not listed: type their name
  for (const io::PortInfo& p : io::available_ports())
    b->addItem(p.name + (p.description.isEmpty() ? QString() : QStringLiteral(" \u2013 ") + p.description),
               p.path);
  b->setCurrentText(current);
  return b;
}
/// The Modbus register maps shipped, or a map file's path typed in.
QComboBox* map_box(QWidget* parent, const QString& current) {
  auto* b = new QComboBox(parent);
  b->setEditable(true);
  b->addItem(SourceDialog::tr("HydroCast simulated rig (takes set points)"), QStringLiteral("hydrocast-rig"));
  b->addItem(SourceDialog::tr("Ethernet I/O module, 0–10 V inputs"), QStringLiteral("ethernet-io"));
  b->addItem(SourceDialog::tr("Generic float32 module"), QStringLiteral("generic-daq"));
  const int at = b->findData(current);
  if (at >= 0)
    b->setCurrentIndex(at);
  else
    b->setCurrentText(current);
  return b;
}
QComboBox* baud_box(QWidget* parent, int current) {
  auto* b = new QComboBox(parent);
  for (int r : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600}) b->addItem(QString::number(r), r);
  b->setCurrentText(QString::number(current));
  return b;
}
}  // namespace

SourceDialog::SourceDialog(const SourceSettings& cur, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Data source"));
  kind_ = new QComboBox(this);
  kind_->addItem(tr("Built-in simulated rig"));
  kind_->addItem(tr("Serial port (DAQ line protocol)"));
  kind_->addItem(tr("Modbus RTU"));
  kind_->addItem(tr("File replay"));
  kind_->addItem(tr("Serial port (one line of numbers per sample)"));
  kind_->addItem(tr("Modbus TCP (Ethernet I/O module)"));
  pages_ = new QStackedWidget(this);

  auto* sim = new QWidget(pages_);
  auto* fs = new QFormLayout(sim);
  speed_ = new QDoubleSpinBox(sim);
  speed_->setRange(0.1, 100.0);
  speed_->setSuffix(tr(" \u00d7 real time"));
  speed_->setValue(cur.sim_speed);
  fs->addRow(tr("Speed:"), speed_);
  pages_->addWidget(sim);

  auto* ser = new QWidget(pages_);
  auto* fse = new QFormLayout(ser);
  serial_port_ = port_box(ser, cur.serial_port);
  serial_baud_ = baud_box(ser, cur.serial_baud);
  fse->addRow(tr("Port:"), serial_port_);
  fse->addRow(tr("Baud rate:"), serial_baud_);
  pages_->addWidget(ser);

  auto* mb = new QWidget(pages_);
  auto* fm = new QFormLayout(mb);
  modbus_port_ = port_box(mb, cur.modbus_port);
  modbus_baud_ = baud_box(mb, cur.modbus_baud);
  modbus_unit_ = new QSpinBox(mb);
  modbus_unit_->setRange(1, 247);
  modbus_unit_->setValue(cur.modbus_unit);
  fm->addRow(tr("Port:"), modbus_port_);
  fm->addRow(tr("Baud rate:"), modbus_baud_);
  fm->addRow(tr("Unit address:"), modbus_unit_);
  modbus_map_ = map_box(mb, cur.modbus_map);
  modbus_map_->setObjectName(QStringLiteral("modbus-map"));
  fm->addRow(tr("Register map:"), modbus_map_);
  pages_->addWidget(mb);

  auto* rp = new QWidget(pages_);
  auto* fr = new QFormLayout(rp);
  auto* row = new QHBoxLayout();
  replay_file_ = new QLineEdit(cur.replay_file, rp);
  auto* browse = new QPushButton(tr("Browse\u2026"), rp);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Campaign file to replay"), replay_file_->text(),
                                                   tr("HydroCast campaigns (*.hcdb)"));
    if (!f.isEmpty()) replay_file_->setText(f);
  });
  row->addWidget(replay_file_, 1);
  row->addWidget(browse);
  fr->addRow(tr("Campaign file:"), row);
  pages_->addWidget(rp);

  auto* tx = new QWidget(pages_);
  auto* ft = new QFormLayout(tx);
  text_port_ = port_box(tx, cur.text_port);
  text_baud_ = baud_box(tx, cur.text_baud);
  auto* prow = new QHBoxLayout();
  text_profile_ = new QLineEdit(cur.text_profile, tx);
  text_profile_->setObjectName(QStringLiteral("text-profile"));
  text_profile_->setPlaceholderText(tr("the device's text profile (JSON): columns, units, delimiter"));
  auto* pbrowse = new QPushButton(tr("Browse\u2026"), tx);
  connect(pbrowse, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, tr("Text profile"), text_profile_->text(),
                                                   tr("Text profiles (*.json)"));
    if (!f.isEmpty()) text_profile_->setText(f);
  });
  prow->addWidget(text_profile_, 1);
  prow->addWidget(pbrowse);
  ft->addRow(tr("Port:"), text_port_);
  ft->addRow(tr("Baud rate:"), text_baud_);
  ft->addRow(tr("Profile:"), prow);
  pages_->addWidget(tx);

  auto* mt = new QWidget(pages_);
  auto* fmt = new QFormLayout(mt);
  tcp_host_ = new QLineEdit(cur.modbus_tcp_host, mt);
  tcp_host_->setObjectName(QStringLiteral("modbus-tcp-host"));
  tcp_port_ = new QSpinBox(mt);
  tcp_port_->setRange(1, 65535);
  tcp_port_->setValue(cur.modbus_tcp_port);
  tcp_unit_ = new QSpinBox(mt);
  tcp_unit_->setRange(0, 255);
  tcp_unit_->setSpecialValueText(tr("the map's"));
  tcp_unit_->setValue(cur.modbus_tcp_unit);
  tcp_map_ = map_box(mt, cur.modbus_tcp_map);
  fmt->addRow(tr("Address:"), tcp_host_);
  fmt->addRow(tr("TCP port:"), tcp_port_);
  fmt->addRow(tr("Unit id:"), tcp_unit_);
  fmt->addRow(tr("Register map:"), tcp_map_);
  pages_->addWidget(mt);

  connect(kind_, &QComboBox::currentIndexChanged, pages_, &QStackedWidget::setCurrentIndex);
  for (int i = 0; i < kKindCount; ++i)
    if (cur.kind == QLatin1String(kKinds[i])) kind_->setCurrentIndex(i);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    // a text profile that does not make sense is refused here, with its field named
    if (kind_->currentIndex() == kTextKind) {
      try {
        io::load_text_profile(text_profile_->text().toStdString());
      } catch (const io::TextProfileError& e) {
        QMessageBox::warning(this, tr("Text profile"), QString::fromUtf8(e.what()));
        return;
      }
    }
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* lay = new QVBoxLayout(this);
  auto* top = new QFormLayout();
  top->addRow(tr("Source:"), kind_);
  lay->addLayout(top);
  lay->addWidget(pages_);
  lay->addWidget(buttons);
}

SourceSettings SourceDialog::settings() const {
  SourceSettings s;
  s.kind = QString::fromLatin1(kKinds[std::clamp(kind_->currentIndex(), 0, kKindCount - 1)]);
  s.sim_speed = speed_->value();
  auto port = [](QComboBox* b) {
    const QVariant d = b->currentData();
    return d.isValid() && b->currentText() == b->itemText(b->currentIndex()) ? d.toString()
                                                                             : b->currentText();
  };
  s.serial_port = port(serial_port_);
  s.serial_baud = serial_baud_->currentText().toInt();
  s.modbus_port = port(modbus_port_);
  s.modbus_baud = modbus_baud_->currentText().toInt();
  s.modbus_unit = modbus_unit_->value();
  s.modbus_map = port(modbus_map_);
  s.replay_file = replay_file_->text();
  s.text_port = port(text_port_);
  s.text_baud = text_baud_->currentText().toInt();
  s.text_profile = text_profile_->text();
  s.modbus_tcp_host = tcp_host_->text().trimmed();
  s.modbus_tcp_port = tcp_port_->value();
  s.modbus_tcp_unit = tcp_unit_->value();
  s.modbus_tcp_map = port(tcp_map_);
  return s;
}

}  // namespace hydrocast::ui
