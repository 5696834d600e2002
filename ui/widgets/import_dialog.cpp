// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/import_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QDoubleValidator>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "data/campaign_store.hpp"
#include "data/csv_sniff.hpp"

namespace hydrocast::ui {
namespace {

constexpr qint64 kHeadBytes = 256 * 1024;  // enough for the preview and the sniffer's 200 lines
enum Col { kFile, kChannel, kUnit, kGain, kOffset, kCalibrate, kCols };

enum class Kind { none, pressure, flow, length, temperature, time };

struct ChannelDef {
  const char* base;  ///< HydroCast column base ("" : not imported)
  const char* label;
  Kind kind;
};

// what a file column can be (docs/file-formats.md, "Campaign CSV")
const ChannelDef kChannels[] = {
    {"", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "\u2014 not imported"), Kind::none},
    {"t", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "time t"), Kind::time},
    {"pn", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "cap-side pressure pn"), Kind::pressure},
    {"pr", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "rod-side pressure pr"), Kind::pressure},
    {"qs", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "inlet flow qs"), Kind::flow},
    {"T", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "oil temperature T"), Kind::temperature},
    {"x", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "displacement x"), Kind::length},
    {"stroke_id", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "stroke id"), Kind::none},
    {"load", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "load set point"), Kind::pressure},
    {"flow", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "flow set point"), Kind::flow},
    {"temp_set", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "temperature set point"),
     Kind::temperature},
    {"phase", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "stroke phase"), Kind::none},
    {"scenario", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "disturbance scenario"), Kind::none},
    {"seq", QT_TRANSLATE_NOOP("hydrocast::ui::ImportDialog", "DAQ sequence number"), Kind::none},
};

struct UnitDef {
  const char* suffix;  ///< the column's unit suffix ("iso": date-times in a t_s column)
  const char* shown;
};

std::vector<UnitDef> units_of(Kind k) {
  switch (k) {
    case Kind::pressure:
      return {{"MPa", "MPa"}, {"bar", "bar"}, {"kPa", "kPa"}, {"Pa", "Pa"}};
    case Kind::flow:
      return {{"Lmin", "L/min"}, {"m3s", "m\u00b3/s"}};
    case Kind::length:
      return {{"mm", "mm"}, {"m", "m"}};
    case Kind::temperature:
      return {{"C", "\u00b0C"}};
    case Kind::time:
      return {{"s", "s"}, {"ms", "ms"}, {"us", "\u00b5s"}, {"iso", "ISO 8601"}};
    case Kind::none:
      break;
  }
  return {};
}

int channel_index(const QString& base) {
  for (int i = 0; i < static_cast<int>(std::size(kChannels)); ++i)
    if (base == QLatin1String(kChannels[i].base)) return i;
  return -1;
}

/// A file column named as HydroCast names its columns ("pn_bar", "stroke_id"): its channel and unit.
std::pair<QString, QString> channel_of_name(const QString& name) {
  if (name == QLatin1String("X_Value"))
    return {QStringLiteral("t"), QStringLiteral("s")};  // a LabVIEW file's x
  if (channel_index(name) > 0 && units_of(kChannels[channel_index(name)].kind).empty()) return {name, {}};
  const int us = name.lastIndexOf('_');
  if (us <= 0) return {};
  const QString base = name.left(us), unit = name.mid(us + 1);
  const int c = channel_index(base);
  if (c <= 0) return {};
  for (const UnitDef& u : units_of(kChannels[c].kind))
    if (unit == QLatin1String(u.suffix) && unit != QLatin1String("iso")) return {base, unit};
  return {};
}

double number_of(const QLineEdit* e, double def) {
  bool ok = false;
  const double v = QLocale().toDouble(e->text(), &ok);
  if (ok) return v;
  const double c = e->text().toDouble(&ok);  // a point also when the locale writes a comma
  return ok ? c : def;
}

QString text_of(double v) { return QLocale().toString(v, 'g', 10); }

QDoubleSpinBox* set_point_box(QWidget* parent, double max, const QString& suffix) {
  auto* b = new QDoubleSpinBox(parent);
  b->setRange(-1.0, max);
  b->setDecimals(2);
  b->setSuffix(suffix);
  b->setSpecialValueText(ImportDialog::tr("from the file / not given"));
  b->setValue(-1.0);
  return b;
}

}  // namespace

ImportDialog::ImportDialog(const QString& campaign, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Import data"));
  setObjectName(QStringLiteral("import-dialog"));
  resize(1040, 760);
  auto* top = new QVBoxLayout(this);

  auto* files = new QFormLayout;
  auto path_row = [this](QLineEdit*& edit, const QString& name, void (ImportDialog::*browse)()) {
    auto* row = new QHBoxLayout;
    edit = new QLineEdit(this);
    edit->setObjectName(name);
    auto* b = new QPushButton(tr("Browse\u2026"), this);
    connect(b, &QPushButton::clicked, this, browse);
    row->addWidget(edit, 1);
    row->addWidget(b);
    return row;
  };
  files->addRow(tr("File:"), path_row(file_edit_, QStringLiteral("import-file"), &ImportDialog::browseFile));
  files->addRow(tr("Into campaign:"),
                path_row(campaign_edit_, QStringLiteral("import-campaign"), &ImportDialog::browseCampaign));
  campaign_edit_->setText(campaign);
  campaign_edit_->setToolTip(tr("A campaign that does not exist yet is created"));
  connect(file_edit_, &QLineEdit::editingFinished, this, [this] {
    if (file_edit_->text() != file_) setFile(file_edit_->text());
  });
  top->addLayout(files);

  auto* fmt = new QHBoxLayout;
  delimiter_ = new QComboBox(this);
  delimiter_->addItem(tr("comma ,"), QChar(','));
  delimiter_->addItem(tr("semicolon ;"), QChar(';'));
  delimiter_->addItem(tr("tab"), QChar('\t'));
  decimal_ = new QComboBox(this);
  decimal_->addItem(tr("point 1.5"), false);
  decimal_->addItem(tr("comma 1,5"), true);
  header_line_ = new QSpinBox(this);
  header_line_->setRange(1, 9999);
  header_line_->setToolTip(tr("The line the column names are on; the lines before it are skipped"));
  profile_ = new QComboBox(this);
  profile_->setObjectName(QStringLiteral("import-profile"));
  profile_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  profile_->setMinimumContentsLength(12);
  profile_name_ = new QLineEdit(this);
  profile_name_->setPlaceholderText(tr("profile name"));
  auto* save = new QPushButton(tr("Save profile"), this);
  for (QWidget* w : std::initializer_list<QWidget*>{
           new QLabel(tr("Delimiter:"), this), delimiter_, new QLabel(tr("Decimal:"), this), decimal_,
           new QLabel(tr("Header line:"), this), header_line_, new QLabel(tr("Profile:"), this), profile_,
           profile_name_, save})
    fmt->addWidget(w);
  fmt->addStretch();
  top->addLayout(fmt);
  connect(delimiter_, &QComboBox::currentIndexChanged, this, &ImportDialog::resplit);
  connect(header_line_, &QSpinBox::valueChanged, this, &ImportDialog::resplit);
  connect(profile_, &QComboBox::currentIndexChanged, this, &ImportDialog::applyProfile);
  connect(save, &QPushButton::clicked, this, [this] {
    QString err;
    const QString name = profile_name_->text().trimmed();
    if (saveProfile(name, &err))
      showStatus(tr("Profile \u201c%1\u201d saved in %2").arg(name, profileDir()), false);
    else
      showStatus(err, true);
  });

  preview_ = new QTableWidget(this);
  preview_->setObjectName(QStringLiteral("import-preview"));
  preview_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  preview_->setMinimumHeight(150);
  auto* pbox = new QGroupBox(tr("First rows of the file"), this);
  (new QVBoxLayout(pbox))->addWidget(preview_);
  top->addWidget(pbox, 2);

  mapping_ = new QTableWidget(0, kCols, this);
  mapping_->setObjectName(QStringLiteral("import-mapping"));
  mapping_->setHorizontalHeaderLabels(
      {tr("File column"), tr("HydroCast channel"), tr("Unit"), tr("Gain"), tr("Offset"), QString()});
  mapping_->horizontalHeader()->setSectionResizeMode(kChannel, QHeaderView::Stretch);
  mapping_->verticalHeader()->hide();
  auto* mbox = new QGroupBox(tr("Columns: value = raw \u00d7 gain + offset, in the unit chosen"), this);
  (new QVBoxLayout(mbox))->addWidget(mapping_);
  top->addWidget(mbox, 3);

  auto* more = new QFormLayout;
  auto* time_row = new QHBoxLayout;
  time_from_ = new QComboBox(this);
  time_from_->addItems({tr("from the time column"), tr("from the sample index")});
  rate_ = new QDoubleSpinBox(this);
  rate_->setRange(0.001, 1e6);
  rate_->setDecimals(3);
  rate_->setValue(100.0);
  rate_->setSuffix(QStringLiteral(" Hz"));
  rate_->setEnabled(false);
  connect(time_from_, &QComboBox::currentIndexChanged, this, [this](int i) { rate_->setEnabled(i == 1); });
  time_row->addWidget(time_from_);
  time_row->addWidget(rate_);
  time_row->addStretch();
  more->addRow(tr("Time:"), time_row);
  strokes_ = new QComboBox(this);
  strokes_->addItems({tr("one stroke, or by the stroke id column"), tr("detected from the displacement")});
  more->addRow(tr("Strokes:"), strokes_);
  auto* sp = new QHBoxLayout;
  load_ = set_point_box(this, 100.0, QStringLiteral(" MPa"));
  flow_ = set_point_box(this, 1000.0, QStringLiteral(" L/min"));
  temp_ = set_point_box(this, 200.0, QStringLiteral(" \u00b0C"));
  for (QWidget* w :
       std::initializer_list<QWidget*>{new QLabel(tr("load"), this), load_, new QLabel(tr("flow"), this),
                                       flow_, new QLabel(tr("temperature"), this), temp_})
    sp->addWidget(w);
  sp->addStretch();
  more->addRow(tr("Set points:"), sp);
  top->addLayout(more);

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("import-status"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  top->addWidget(progress_);
  top->addWidget(status_);
  auto* buttons = new QDialogButtonBox(this);
  import_ = buttons->addButton(tr("Import"), QDialogButtonBox::AcceptRole);
  cancel_ = buttons->addButton(QDialogButtonBox::Close);
  connect(import_, &QPushButton::clicked, this, &ImportDialog::startImport);
  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (job_.running())
      cancelImport();
    else
      reject();
  });
  top->addWidget(buttons);
  loadProfiles();
}

ImportDialog::~ImportDialog() { job_.cancel(); }

QString ImportDialog::profileDir() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/import-profiles");
}

void ImportDialog::setCampaign(const QString& path) { campaign_edit_->setText(path); }
QString ImportDialog::campaign() const { return campaign_edit_->text(); }

void ImportDialog::browseFile() {
  const QString f = QFileDialog::getOpenFileName(this, tr("Import data"), QFileInfo(file_).absolutePath(),
                                                 tr("Logs (*.csv *.txt *.tsv *.dat *.lvm);;All files (*)"));
  if (!f.isEmpty()) setFile(f);
}

void ImportDialog::browseCampaign() {
  const QString f =
      QFileDialog::getSaveFileName(this, tr("Into campaign"), campaign(), tr("HydroCast campaigns (*.hcdb)"),
                                   nullptr, QFileDialog::DontConfirmOverwrite);
  if (!f.isEmpty()) setCampaign(f);
}

bool ImportDialog::setFile(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    showStatus(tr("Cannot read %1: %2").arg(path, f.errorString()), true);
    return false;
  }
  const QByteArray head = f.read(kHeadBytes);
  file_ = path;
  file_edit_->setText(path);
  head_.assign(head.constData(), static_cast<std::size_t>(head.size()));
  if (head.size() == kHeadBytes) {  // the preview needs whole lines only
    const auto nl = head_.rfind('\n');
    if (nl != std::string::npos) head_.resize(nl + 1);
  }
  // a saved profile made for this header comes first; otherwise the sniffer's guess
  for (std::size_t k = 0; k < profiles_.size(); ++k) {
    const CsvSniff s = split_csv(head_, profiles_[k].options.delimiter, profiles_[k].options.header_line, 0);
    QStringList h;
    for (const auto& c : s.header) h << QString::fromStdString(c);
    if (!h.isEmpty() && h == profiles_[k].header) {
      if (profile_->currentIndex() == static_cast<int>(k) + 1)
        applyProfile(static_cast<int>(k) + 1);
      else
        profile_->setCurrentIndex(static_cast<int>(k) + 1);  // applies it
      showStatus(tr("The file has the header of profile \u201c%1\u201d: its mapping is filled in.")
                     .arg(profiles_[k].name),
                 false);
      return true;
    }
  }
  const CsvSniff s = sniff_csv(head_);
  {
    const QSignalBlocker b1(delimiter_), b2(header_line_), b3(profile_);
    delimiter_->setCurrentIndex(delimiter_->findData(QChar(s.delimiter)));
    decimal_->setCurrentIndex(s.decimal_comma ? 1 : 0);
    header_line_->setValue(static_cast<int>(s.header_line));
    profile_->setCurrentIndex(0);
  }
  filling_ = true;  // one fill of the mapping, below
  resplit();
  filling_ = false;
  fillMapping(nullptr);
  if (s.lvm)
    showStatus(tr("A LabVIEW measurement file: its header gives the delimiter, the decimal separator and "
                  "the column names; later segments are read on. Map the columns."),
               false);
  else
    showStatus(tr("Guessed from the first lines: check the delimiter, decimal separator and header line, "
                  "then map the columns."),
               false);
  return true;
}

void ImportDialog::resplit() {
  const CsvSniff s = split_csv(head_, delimiter_->currentData().toChar().toLatin1(),
                               static_cast<std::size_t>(header_line_->value()), 20);
  QStringList h;
  for (const auto& c : s.header) h << QString::fromStdString(c);
  rows_ = s.rows;
  row_lines_ = s.row_lines;
  const bool changed = h != header_;
  header_ = h;
  fillPreview();
  if (changed && !filling_) fillMapping(nullptr);
}

void ImportDialog::fillPreview() {
  preview_->clear();
  preview_->setColumnCount(static_cast<int>(header_.size()));
  preview_->setRowCount(static_cast<int>(rows_.size()));
  preview_->setHorizontalHeaderLabels(header_);
  QStringList lines;  // the file's own line numbers, as an error names them
  for (std::size_t l : row_lines_) lines << QString::number(l);
  preview_->setVerticalHeaderLabels(lines);
  for (std::size_t r = 0; r < rows_.size(); ++r)
    for (std::size_t c = 0; c < rows_[r].size() && c < static_cast<std::size_t>(header_.size()); ++c)
      preview_->setItem(static_cast<int>(r), static_cast<int>(c),
                        new QTableWidgetItem(QString::fromStdString(rows_[r][c])));
  preview_->resizeColumnsToContents();
}

void ImportDialog::fillUnits(int row) {
  auto* ch = static_cast<QComboBox*>(mapping_->cellWidget(row, kChannel));
  auto* un = static_cast<QComboBox*>(mapping_->cellWidget(row, kUnit));
  const QSignalBlocker b(un);
  un->clear();
  const int c = ch->currentIndex();
  for (const UnitDef& u : units_of(c >= 0 ? kChannels[c].kind : Kind::none))
    un->addItem(QString::fromUtf8(u.shown), QString::fromLatin1(u.suffix));
  un->setEnabled(un->count() > 1);
}

void ImportDialog::fillMapping(const ImportOptions* from) {
  filling_ = true;
  mapping_->setRowCount(static_cast<int>(header_.size()));
  for (int r = 0; r < header_.size(); ++r) {
    const QString name = header_[r];
    auto* item = new QTableWidgetItem(name);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    mapping_->setItem(r, kFile, item);
    auto* ch = new QComboBox(mapping_);
    for (const ChannelDef& c : kChannels) ch->addItem(tr(c.label), QString::fromLatin1(c.base));
    mapping_->setCellWidget(r, kChannel, ch);
    mapping_->setCellWidget(r, kUnit, new QComboBox(mapping_));
    for (Col k : {kGain, kOffset}) {
      auto* e = new QLineEdit(mapping_);
      e->setValidator(new QDoubleValidator(e));
      e->setText(text_of(k == kGain ? 1.0 : 0.0));
      mapping_->setCellWidget(r, k, e);
    }
    auto* cal = new QPushButton(tr("Two-point\u2026"), mapping_);
    cal->setToolTip(tr("Gain and offset from two readings: raw A is value A, raw B is value B"));
    connect(cal, &QPushButton::clicked, this, [this, r] { askTwoPoint(r); });
    mapping_->setCellWidget(r, kCalibrate, cal);
    connect(ch, &QComboBox::currentIndexChanged, this, [this, r] { fillUnits(r); });
    // the channel: the profile's, or the column's own name when it is a HydroCast column
    std::pair<QString, QString> m = channel_of_name(name);
    if (from) {
      m = {};
      const auto it = from->column_map.find(name.toStdString());
      const QString target = it != from->column_map.end() ? QString::fromStdString(it->second) : name;
      const bool skipped = std::find(from->skip_columns.begin(), from->skip_columns.end(),
                                     name.toStdString()) != from->skip_columns.end();
      if (!skipped) m = channel_of_name(target);
      if (m.first == QLatin1String("t") && from->iso_time) m.second = QStringLiteral("iso");
      const auto sc = from->scale.find(name.toStdString());
      if (sc != from->scale.end()) setScale(r, sc->second.first, sc->second.second);
    }
    setMapping(r, m.first, m.second);
  }
  mapping_->resizeColumnsToContents();
  mapping_->horizontalHeader()->setSectionResizeMode(kChannel, QHeaderView::Stretch);
  filling_ = false;
}

void ImportDialog::setMapping(int row, const QString& channel, const QString& unit) {
  auto* ch = static_cast<QComboBox*>(mapping_->cellWidget(row, kChannel));
  if (!ch) return;
  ch->setCurrentIndex(std::max(0, channel_index(channel)));
  fillUnits(row);
  auto* un = static_cast<QComboBox*>(mapping_->cellWidget(row, kUnit));
  const int u = un->findData(unit);
  if (u >= 0) un->setCurrentIndex(u);
}

QString ImportDialog::channelOf(int row) const {
  const auto* ch = static_cast<QComboBox*>(mapping_->cellWidget(row, kChannel));
  return ch ? ch->currentData().toString() : QString();
}

QString ImportDialog::unitOf(int row) const {
  const auto* un = static_cast<QComboBox*>(mapping_->cellWidget(row, kUnit));
  return un ? un->currentData().toString() : QString();
}

void ImportDialog::setScale(int row, double gain, double offset) {
  if (auto* g = static_cast<QLineEdit*>(mapping_->cellWidget(row, kGain))) g->setText(text_of(gain));
  if (auto* o = static_cast<QLineEdit*>(mapping_->cellWidget(row, kOffset))) o->setText(text_of(offset));
}

bool ImportDialog::setTwoPoint(int row, double raw_a, double value_a, double raw_b, double value_b) {
  if (!(raw_b != raw_a) || !std::isfinite(raw_a) || !std::isfinite(raw_b) || !std::isfinite(value_a) ||
      !std::isfinite(value_b))
    return false;
  const double gain = (value_b - value_a) / (raw_b - raw_a);
  setScale(row, gain, value_a - gain * raw_a);
  return true;
}

std::pair<double, double> ImportDialog::scaleOf(int row) const {
  const auto* g = static_cast<QLineEdit*>(mapping_->cellWidget(row, kGain));
  const auto* o = static_cast<QLineEdit*>(mapping_->cellWidget(row, kOffset));
  return {g ? number_of(g, 1.0) : 1.0, o ? number_of(o, 0.0) : 0.0};
}

void ImportDialog::askTwoPoint(int row) {
  QDialog d(this);
  d.setWindowTitle(tr("Two-point calibration of %1").arg(header_.value(row)));
  auto* f = new QFormLayout(&d);
  QLineEdit* e[4];
  const QString labels[4] = {tr("raw A"), tr("value A"), tr("raw B"), tr("value B")};
  for (int k = 0; k < 4; ++k) {
    e[k] = new QLineEdit(&d);
    e[k]->setValidator(new QDoubleValidator(e[k]));
    f->addRow(labels[k] + QLatin1Char(':'), e[k]);
  }
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
  connect(bb, &QDialogButtonBox::accepted, &d, &QDialog::accept);
  connect(bb, &QDialogButtonBox::rejected, &d, &QDialog::reject);
  f->addRow(bb);
  if (d.exec() != QDialog::Accepted) return;
  if (!setTwoPoint(row, number_of(e[0], NAN), number_of(e[1], NAN), number_of(e[2], NAN),
                   number_of(e[3], NAN)))
    showStatus(tr("Two-point calibration: give four numbers, with two different raw values."), true);
}

void ImportDialog::setRate(double hz) {
  time_from_->setCurrentIndex(hz > 0 ? 1 : 0);
  if (hz > 0) rate_->setValue(hz);
}

void ImportDialog::setDetectStrokes(bool on) { strokes_->setCurrentIndex(on ? 1 : 0); }

void ImportDialog::setSetPoints(double load_mpa, double flow_lmin, double temp_c) {
  load_->setValue(std::isfinite(load_mpa) ? load_mpa : -1.0);
  flow_->setValue(std::isfinite(flow_lmin) ? flow_lmin : -1.0);
  temp_->setValue(std::isfinite(temp_c) ? temp_c : -1.0);
}

ImportOptions ImportDialog::options() const {
  ImportOptions o;
  o.delimiter = delimiter_->currentData().toChar().toLatin1();
  o.decimal_comma = decimal_->currentData().toBool();
  o.header_line = static_cast<std::size_t>(header_line_->value());
  o.allow_missing = true;  // a real log has gaps: cleaning handles missing values
  if (time_from_->currentIndex() == 1) o.rate = rate_->value();
  o.detect_strokes = strokes_->currentIndex() == 1;
  auto set_point = [](const QDoubleSpinBox* b, double f) { return b->value() < 0 ? kNaN : b->value() * f; };
  o.set_load_pa = set_point(load_, 1e6);
  o.set_flow_m3s = set_point(flow_, 1.0 / 6e4);
  o.set_temp_c = set_point(temp_, 1.0);
  for (int r = 0; r < mapping_->rowCount(); ++r) {
    const std::string name = header_.value(r).toStdString();
    const QString ch = channelOf(r), unit = unitOf(r);
    if (ch.isEmpty()) {
      o.skip_columns.push_back(name);
      continue;
    }
    QString target = ch;
    if (unit == QLatin1String("iso")) {
      target += QStringLiteral("_s");
      o.iso_time = true;
    } else if (!unit.isEmpty()) {
      target += QLatin1Char('_') + unit;
    }
    o.column_map[name] = target.toStdString();
    const auto [gain, offset] = scaleOf(r);
    if (gain != 1.0 || offset != 0.0) o.scale[name] = {gain, offset};
  }
  return o;
}

void ImportDialog::loadProfiles() {
  profiles_.clear();
  const QSignalBlocker b(profile_);
  profile_->clear();
  profile_->addItem(tr("(none)"));
  const QDir dir(profileDir());
  for (const QString& f : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
    QFile in(dir.filePath(f));
    if (!in.open(QIODevice::ReadOnly)) continue;
    const std::string text = in.readAll().toStdString();
    try {
      Profile p;
      p.options = parse_import_profile(text);
      const auto j = nlohmann::json::parse(text);
      p.name = QString::fromStdString(j.value("name", QFileInfo(f).completeBaseName().toStdString()));
      for (const auto& c : j.value("header", std::vector<std::string>{}))
        p.header << QString::fromStdString(c);
      p.path = dir.filePath(f);
      profiles_.push_back(std::move(p));
      profile_->addItem(profiles_.back().name);
    } catch (const std::exception&) {
      continue;  // not a profile of ours: left alone
    }
  }
}

void ImportDialog::applyProfile(int index) {
  if (index <= 0 || index > static_cast<int>(profiles_.size())) return;
  const Profile& p = profiles_[static_cast<std::size_t>(index - 1)];
  const ImportOptions& o = p.options;
  {
    const QSignalBlocker b1(delimiter_), b2(header_line_);
    delimiter_->setCurrentIndex(std::max(0, delimiter_->findData(QChar(o.delimiter))));
    decimal_->setCurrentIndex(o.decimal_comma ? 1 : 0);
    header_line_->setValue(static_cast<int>(o.header_line));
  }
  filling_ = true;
  resplit();
  filling_ = false;
  fillMapping(&o);
  setRate(o.rate);
  setDetectStrokes(o.detect_strokes);
  setSetPoints(o.set_load_pa * 1e-6, o.set_flow_m3s * 6e4, o.set_temp_c);
  profile_name_->setText(p.name);
}

bool ImportDialog::saveProfile(const QString& name, QString* error) {
  if (name.isEmpty()) {
    if (error) *error = tr("Give the profile a name.");
    return false;
  }
  if (!QDir().mkpath(profileDir())) {
    if (error) *error = tr("Cannot make the folder %1").arg(profileDir());
    return false;
  }
  QString file = name;
  for (QChar& c : file)
    if (!c.isLetterOrNumber() && c != QLatin1Char('-') && c != QLatin1Char('_')) c = QLatin1Char('-');
  const QString path = profileDir() + QLatin1Char('/') + file + QStringLiteral(".json");
  auto j = nlohmann::json::parse(import_profile_to_json(options()));
  j["name"] = name.toStdString();
  std::vector<std::string> h;
  for (const QString& c : header_) h.push_back(c.toStdString());
  j["header"] = h;
  QFile out(path);
  if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
      out.write(QByteArray::fromStdString(j.dump(2) + "\n")) < 0 || !out.flush()) {
    if (error) *error = tr("Cannot write %1: %2").arg(path, out.errorString());
    return false;
  }
  out.close();
  loadProfiles();
  for (std::size_t k = 0; k < profiles_.size(); ++k)
    if (profiles_[k].path == path) {
      const QSignalBlocker b(profile_);
      profile_->setCurrentIndex(static_cast<int>(k) + 1);
    }
  return true;
}

void ImportDialog::showStatus(const QString& text, bool error) {
  status_->setText(text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b00020") : QString());
}

bool ImportDialog::startImport() {
  if (job_.running()) return false;
  if (file_.isEmpty() || campaign().isEmpty()) {
    showStatus(tr("Choose the file to import and the campaign to import into."), true);
    return false;
  }
  const ImportOptions opt = options();
  const std::string file = file_.toStdString(), camp = campaign().toStdString();
  progress_->setValue(0);
  import_->setEnabled(false);
  cancel_->setText(tr("Cancel"));
  showStatus(tr("Importing %1\u2026").arg(QFileInfo(file_).fileName()), false);
  struct Result {
    ImportReport rep;
    bool created = false;
  };
  QPointer<QProgressBar> bar(progress_);
  BackgroundJob* job = &job_;
  const bool ok = job_.start<Result>(
      [opt, file, camp, bar, job]() {
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read '" + file + "'");
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        ImportOptions o = opt;
        o.progress = [bar, job](double f) {
          QMetaObject::invokeMethod(bar, [bar, f] {
            if (bar) bar->setValue(static_cast<int>(f * 900));  // the last tenth: storing
          });
          return !job->cancelled();
        };
        ParsedCsv parsed;
        try {
          parsed = parse_campaign_csv(text, o);
        } catch (const CsvError& e) {
          throw std::runtime_error(std::filesystem::path(file).filename().string() + ": " + e.what());
        }
        if (job->cancelled()) throw CsvCancelled();
        Result r;
        const bool create = !std::filesystem::exists(camp);
        try {
          auto store = create ? CampaignStore::create(camp) : CampaignStore::open(camp);
          r.created = create;
          r.rep = store_parsed_csv(parsed, store);
        } catch (...) {
          if (create) {  // only a file this import made; never an existing one
            std::error_code ec;
            for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(camp + s, ec);
          }
          throw;
        }
        return r;
      },
      [this](std::shared_ptr<Result> r) {
        progress_->setValue(1000);
        import_->setEnabled(true);
        cancel_->setText(tr("Close"));
        const ImportReport& rep = r->rep;
        QString s = tr("Imported %1 rows: %2 strokes, %3 samples of no stroke, into %4%5.")
                        .arg(rep.rows)
                        .arg(rep.strokes)
                        .arg(rep.unassigned_samples)
                        .arg(campaign(), r->created ? tr(" (created)") : QString());
        for (const auto& c : rep.missing_channels)
          if (c == "qs")
            s += QLatin1Char(' ') +
                 tr("The file has no flow column: the inlet flow is stored as missing (NaN). To train on it, "
                    "choose the theoretical stage-1 target (the flow from the displacement, eq. 20) and the "
                    "cascade's inputs for the single network; the eq. 17 and physics-oracle baselines need "
                    "the measured flow and are left out.");
        if (!rep.ignored_columns.empty()) {
          QStringList cols;
          for (const auto& c : rep.ignored_columns) cols << QString::fromStdString(c);
          s += QLatin1Char(' ') + tr("Not imported: %1.").arg(cols.join(QStringLiteral(", ")));
        }
        showStatus(s, false);
        emit imported(campaign(), s);
      },
      [this](const QString& msg) {
        progress_->setValue(0);
        import_->setEnabled(true);
        cancel_->setText(tr("Close"));
        const QString shown = msg == QLatin1String("import cancelled")
                                  ? tr("Import cancelled: nothing was stored.")
                                  : tr("Nothing imported: %1").arg(msg);
        showStatus(shown, true);
        emit importFailed(shown);
      });
  return ok;
}

void ImportDialog::cancelImport() { job_.cancel(); }

}  // namespace hydrocast::ui
