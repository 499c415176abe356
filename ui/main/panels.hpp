#pragma once
// The window's panels, as one set of pointers for the pieces that build, render or export
// them (dock layout, panel rendering, exports). The widgets belong to the main window.
QT_BEGIN_NAMESPACE
class QTableView;
class QWidget;
QT_END_NAMESPACE

namespace gp::ui {

class AdevChart;
class CoefficientCharts;
class CoefficientNotes;
class CoefficientTable;
class CompareView;
class FingerprintPane;
class ImfViewer;
class NoiseShareChart;
class SettingsPanel;

struct Panels {
    FingerprintPane* fingerprint = nullptr;   // the central 3D view
    CompareView* compare = nullptr;           // the compare tab
    SettingsPanel* settings = nullptr;
    AdevChart* adev = nullptr;
    CoefficientCharts* coeffs = nullptr;
    NoiseShareChart* share = nullptr;
    ImfViewer* imf = nullptr;
    CoefficientTable* table = nullptr;
    CoefficientNotes* notes = nullptr;   // under the table
    QWidget* tablePanel = nullptr;       // the table and its notes (the dock's content)
    QTableView* datasetView = nullptr;
};

}   // namespace gp::ui
