// SPDX-License-Identifier: GPL-3.0-or-later
// Campaign -> Import data...: a log from any rig into a campaign. A preview of
// the file's first rows with the delimiter, decimal separator and header line
// guessed (data/csv_sniff.hpp) and changeable; each file column mapped to a
// HydroCast channel with its unit, a gain and offset or a two-point
// calibration; time from a column (s, ms, µs or ISO date-times) or from the
// sample index at a rate; strokes from a stroke-id column or cut by the stroke
// detector; set points typed in where the file has none. The mapping is saved
// as a named import profile (JSON, the format `hydrocast-cli import-csv
// --profile` reads) in the user's data folder and chosen again for a file with
// the same header. The import runs off the GUI thread with progress and
// cancel, all or nothing (data/csv.hpp). See docs/gui.md, "Import".
#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>
#include <string>
#include <vector>

#include "data/csv.hpp"
#include "presenters/background_job.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace hydrocast::ui {

class ImportDialog : public QDialog {
  Q_OBJECT
 public:
  /// `campaign`: the campaign to import into (created when it does not exist).
  explicit ImportDialog(const QString& campaign, QWidget* parent = nullptr);
  ~ImportDialog() override;

  /// Reads the file's first lines, guesses its settings (or takes a saved profile made for its
  /// header) and fills the preview and the mapping. False (and the reason in status()) when unreadable.
  bool setFile(const QString& path);
  void setCampaign(const QString& path);
  QString campaign() const;

  /// The mapping of file column `row`: channel base name ("pn", "t", "stroke_id"; empty: not
  /// imported) and unit suffix ("bar", "ms", "iso" for date-times; empty for a channel without one).
  void setMapping(int row, const QString& channel, const QString& unit = {});
  QString channelOf(int row) const;
  QString unitOf(int row) const;
  void setScale(int row, double gain, double offset);
  /// Two-point calibration of column `row`: raw A reads as value A, raw B as value B.
  /// False when the two raw values are equal.
  bool setTwoPoint(int row, double raw_a, double value_a, double raw_b, double value_b);
  std::pair<double, double> scaleOf(int row) const;
  /// Time from the sample index at `hz` (0: from the time column).
  void setRate(double hz);
  void setDetectStrokes(bool on);
  /// Set points in MPa, L/min, °C (NaN: from the file or not given).
  void setSetPoints(double load_mpa, double flow_lmin, double temp_c);

  /// The import options the form describes.
  ImportOptions options() const;
  /// The file's header with the current delimiter and header line.
  QStringList header() const { return header_; }

  /// Saves the form as profile `name` in profileDir(); false (and why in `error`) when it cannot.
  bool saveProfile(const QString& name, QString* error = nullptr);
  /// Folder of the saved import profiles (in the user's data folder).
  static QString profileDir();

  /// Starts the import (off the GUI thread); false when one runs or the form is incomplete.
  bool startImport();
  void cancelImport();
  bool importing() const { return job_.running(); }

  QComboBox* delimiterBox() const { return delimiter_; }
  QComboBox* decimalBox() const { return decimal_; }
  QSpinBox* headerLineBox() const { return header_line_; }
  QComboBox* profileBox() const { return profile_; }
  QTableWidget* previewTable() const { return preview_; }
  QTableWidget* mappingTable() const { return mapping_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* status() const { return status_; }
  QPushButton* importButton() const { return import_; }

 signals:
  /// The import is stored: `summary` says what was imported, where and what is missing.
  void imported(const QString& campaign, const QString& summary);
  /// The import stopped: cancelled, or an error naming the file's line and column.
  void importFailed(const QString& message);

 private:
  void browseFile();
  void browseCampaign();
  /// Splits the head of the file again with the form's delimiter and header line.
  void resplit();
  void fillPreview();
  void fillMapping(const ImportOptions* from);
  void fillUnits(int row);
  void loadProfiles();
  void applyProfile(int index);
  void showStatus(const QString& text, bool error);
  void askTwoPoint(int row);

  QString file_;
  std::string head_;  ///< the file's first bytes, for the preview
  QStringList header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<std::size_t> row_lines_;
  struct Profile {
    QString name, path;
    QStringList header;
    ImportOptions options;
  };
  std::vector<Profile> profiles_;
  bool filling_ = false;

  QLineEdit* file_edit_ = nullptr;
  QLineEdit* campaign_edit_ = nullptr;
  QComboBox* delimiter_ = nullptr;
  QComboBox* decimal_ = nullptr;
  QSpinBox* header_line_ = nullptr;
  QComboBox* profile_ = nullptr;
  QLineEdit* profile_name_ = nullptr;
  QTableWidget* preview_ = nullptr;
  QTableWidget* mapping_ = nullptr;
  QComboBox* time_from_ = nullptr;
  QDoubleSpinBox* rate_ = nullptr;
  QComboBox* strokes_ = nullptr;
  QDoubleSpinBox* load_ = nullptr;
  QDoubleSpinBox* flow_ = nullptr;
  QDoubleSpinBox* temp_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* import_ = nullptr;
  QPushButton* cancel_ = nullptr;
  BackgroundJob job_;
};

}  // namespace hydrocast::ui
