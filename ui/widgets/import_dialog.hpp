#pragma once
// Import dialog: the first rows of a text recording, the time column, the axis columns,
// their units and the sample rate. The choice is remembered per file layout (the header
// names, delimiter and column count), so the next file of the same logger opens directly.
// What the reader would do with the file's defaults is found by reading its first lines
// (ImportDialog::probe): a sample rate stated in the comments is filled in and named, and a
// file the reader would refuse for want of a setting (no time column and no rate, a time
// column without a unit that fits several) keeps OK disabled with a hint until it is given.
// Accelerometer columns (by name or unit, as the reader recognises them) are never ticked.
#include <QDialog>
#include <optional>
#include <vector>

#include "gyroprint/io/read_options.hpp"
#include "gyroprint/io/recording_reader.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QPushButton;
class QDoubleSpinBox;
class QListWidget;
class QTableWidget;
class QLineEdit;
class QLabel;
QT_END_NAMESPACE

namespace gp::ui {

bool isHdf5File(const QString& path);

// What reading the first lines of a text file with some options gives (the reader's own rules).
struct ImportProbe {
    bool read = false;              // those lines were read without an error
    bool hasTimeColumn = false;     // (read) the reader used a time column
    std::optional<double> rateHz;   // (read, no time column) the rate the file states
    QString rateSource;             // (rateHz) "comment line 1" or "the Xsens preamble"
    QString rateText;               // (comment) the words stating it: "100 Hz"
    // The reader needs a setting the file does not give (NeedsOptionError).
    bool needsRate = false, needsTimeUnit = false;
    QString problem;   // its words, "the file has no time column and ..."
    QString likely;    // a likely time unit ("ms"), "" = none
};

// A text file's first rows as the dialog shows them, read by readPreview on any thread.
struct ImportPreview {
    TextPreview preview;
    bool valid = false;
    QString error;   // (!valid) why the file cannot be previewed
};

class ImportDialog : public QDialog {
    Q_OBJECT
public:
    static constexpr int kPreviewColumns = 64;   // columns the preview table shows
    static constexpr int kNameChars = 48;        // characters of a header name or cell shown
    explicit ImportDialog(const QString& path, QWidget* parent = nullptr);
    // With the preview read beforehand (FileOpener reads it off the GUI thread).
    ImportDialog(const QString& path, ImportPreview preview, QWidget* parent = nullptr);
    // The first rows of a bounded prefix of the file (preview_text); thread-safe.
    static ImportPreview readPreview(const QString& path);
    bool valid() const { return valid_; }
    QString error() const { return error_; }
    ReadOptions options() const;
    void remember() const;   // store this choice for the file's layout

    static QString layoutKey(const TextPreview& p);
    // The stored choice for this file's layout, if any (text files only).
    static std::optional<ReadOptions> remembered(const QString& path);
    // Per column of the preview: an accelerometer, as the reader recognises one (by its name,
    // gp::accelerometer_names, or its unit, gp::is_acceleration_unit).
    static std::vector<bool> accelerometerColumns(const TextPreview& p);
    // The accelerometer columns of a text file that explicit `opts.columns` leave out, by
    // header name (with default columns the reader reports them itself).
    static QStringList unreadAccelerometers(const QString& path, const ReadOptions& opts);
    // Reads the first lines of `path` (a copy of at most ~300 lines) with `opts`.
    static ImportProbe probe(const QString& path, const ReadOptions& opts = {});

    // For tests and the window: the hint under the form ("" = none) and whether a column was
    // recognised as an accelerometer.
    QString hint() const;
    QString rateNote() const;
    bool isAccelerometerColumn(int column) const;   // 0-based

private:
    void fill();
    void updateState();
    bool likelyRateColumn(int c) const;
    bool rateFromFile() const;   // the rate field holds the rate the file states, unchanged
    QString path_;
    TextPreview preview_;
    bool valid_ = false;
    QString error_;
    QTableWidget* table_ = nullptr;
    QComboBox* time_ = nullptr;
    QComboBox* timeUnit_ = nullptr;
    QComboBox* unit_ = nullptr;
    QListWidget* columns_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QLineEdit* label_ = nullptr;
    QLabel* rateNote_ = nullptr;
    QLabel* timeNote_ = nullptr;
    QLabel* hint_ = nullptr;
    QLabel* columnsNote_ = nullptr;   // "the table shows the first 64 of 10000 columns"
    QPushButton* ok_ = nullptr;
    int detectedTime_ = 0;      // index of the time combo as detected
    std::vector<bool> accel_;   // per column: an accelerometer
    ImportProbe probe_;         // the file's defaults
    ImportProbe probeNoTime_;   // with the time column set to none (files with one)
    bool probedNoTime_ = false;
};

}   // namespace gp::ui
