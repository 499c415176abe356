#pragma once
// An open recording and, once analysed, its EMDAV result. Views read these, never write.
#include <QAbstractTableModel>
#include <QString>
#include <memory>
#include <vector>

#include "gyroprint/emdav/emdav.hpp"
#include "gyroprint/io/read_options.hpp"
#include "gyroprint/recording/recording.hpp"
#include "session/analysis_settings.hpp"

namespace gp::ui {

struct Dataset {
    int id = 0;
    QString path;
    QString name;   // file name
    Recording recording;
    ReadOptions options;
    int axis = 0;   // channel analysed
    std::shared_ptr<const EmdavResult> result;
    AnalysisSettings analysed_with;
    int analysed_axis = -1;
    QString status;   // "not analysed", "running", "done in 1.2 s", error text
    // Per-axis results of multi-axis recordings (index = channel); `result` above is the one
    // shown, i.e. axis_results[axis] once that axis was analysed.
    std::vector<std::shared_ptr<const EmdavResult>> axis_results;
    std::vector<AnalysisSettings> axis_settings;
    // Reopened from a .gyroprint.h5 results file: not recomputed, the recording is rebuilt
    // from the stored IMFs + residue. `session_settings` is the stored settings text.
    bool from_session = false;
    QString session_settings;
    // Accelerometer columns of the file that the import's explicit columns left out (the
    // reader names those it skips itself in recording.timing.warnings).
    QStringList unread_accelerometers;

    // Stores an axis result (and shows it when `axis` is that axis).
    void storeResult(int ax, std::shared_ptr<const EmdavResult> r, const AnalysisSettings& s);
    // Switches the shown axis: its stored result, or none (not analysed yet).
    void showAxis(int ax);
    bool axisAnalysed(int ax) const;
    int analysedAxes() const;

    QString label() const;   // sensor label (+ axis if several)
    RateUnit unit() const;
};
using DatasetPtr = std::shared_ptr<Dataset>;

// What the reader said about a recording (TimingReport::warnings, rate_from_comment), short:
// "sample rate 100 Hz from the file's comment line 1 ("100 Hz")", "accelerometer columns not
// read: Accel_X, Accel_Y, Accel_Z", then the other warnings as the reader words them.
// `unreadAccelerometers`: those the import's explicit columns left out (Dataset::unread_accelerometers).
QStringList recordingNotes(const Recording& rec, const QStringList& unreadAccelerometers = {});

class DatasetModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Name, Sensor, Axes, Rate, Duration, Samples, Status, ColumnCount };
    explicit DatasetModel(QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

    DatasetPtr add(Recording rec, ReadOptions opts, const QString& path);
    void remove(int row);
    DatasetPtr at(int row) const;
    DatasetPtr byId(int id) const;
    int rowOf(int id) const;
    const std::vector<DatasetPtr>& all() const { return items_; }
    void changed(int id);   // refresh a row after its result/status changed

private:
    std::vector<DatasetPtr> items_;
    int next_id_ = 1;
};

}   // namespace gp::ui
