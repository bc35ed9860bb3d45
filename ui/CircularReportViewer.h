#pragma once

#include "core/Job.h"
#include "ui/CircularFiguresModel.h"
#include "ui/CircularReportPdf.h"

#include <QPointer>
#include <QWidget>

#include <expected>
#include <functional>
#include <optional>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QSplitter;
class QTableView;

namespace hc::ui {

class DiagnosticsModel;
class VerdictModel;
class PolarDeviationPlot;
struct PolarSeries;

/// Analyse a stored or imported test for display (ISO 230-4 figures, diagnostics) and, given the
/// profile of its machine, diagnose it on that geometry and screw pitch (a trace's own
/// `# pitch_mm` first) and judge it against the profile's tolerances.
std::expected<CircularReportEntry, QString> makeReportEntry(const storage::CircularTestRecord& record,
                                                            const storage::MachineProfile* profile = nullptr);

/// The machine profile of a test's profile id, if known (tolerances, pitch, geometry).
using ProfileLookup = std::function<std::optional<storage::MachineProfile>(qint64 profileId)>;

/// Circular-test report viewer: the polar plot of the checked tests (before/after or any two),
/// their figures and conditions, trace import and PNG/PDF export.
class CircularReportViewer final : public QWidget {
    Q_OBJECT
public:
    explicit CircularReportViewer(QWidget* parent = nullptr);

    /// Replace the loaded tests; all are shown. A test that cannot be analysed is skipped and
    /// named in the error.
    std::expected<void, QString> setTests(const QList<storage::CircularTestRecord>& tests);
    std::expected<void, QString> addTest(const storage::CircularTestRecord& test);
    /// Read and validate a measured trace file (conventions §4); any thread.
    static std::expected<storage::CircularTestRecord, QString> readTrace(const QString& path);
    /// Show a trace read by readTrace() as a new test and announce it (traceImported).
    std::expected<void, QString> addImportedTrace(const storage::CircularTestRecord& record, const QString& path);
    /// readTrace() and addImportedTrace() in one call, blocking (scripts and tests; the toolbar's
    /// Import reads on a worker).
    std::expected<void, QString> importTrace(const QString& path);
    /// Who reads, analyses and stores a trace chosen with the toolbar's Import: given the file,
    /// it returns true when it took the import over (and later shows the stored test with
    /// addImportedTrace), false to let the viewer read the file itself for display only. Unset:
    /// the viewer reads it (on a worker).
    void setImporter(std::function<bool(const QString& path)> importer) { m_importer = std::move(importer); }
    /// What the toolbar's Import does with the chosen file: the importer's job, or a read on a
    /// worker, then addImportedTrace.
    void importFile(const QString& path);
    /// The file of the last successful importTrace (what traceImported refers to).
    const QString& lastImportedPath() const { return m_lastImportedPath; }
    void setMachineName(const QString& name) { m_machineName = name; }
    void setCalibrationSummary(const QString& text) { m_calibrationSummary = text; }
    /// Where the viewer finds each test's machine profile (its tolerances give the verdicts);
    /// unset: the nominal geometry, no verdict. Applies to the tests set from now on.
    void setProfileLookup(ProfileLookup lookup) { m_profiles = std::move(lookup); }

    std::expected<void, QString> exportPng(const QString& path, int width = 1600, int height = 1400);
    std::expected<void, QString> exportPdf(const QString& path);
    /// The PDF report of exportPdf() as bytes, written nowhere (the Save page stages it).
    std::expected<QByteArray, QString> reportPdf();

    /// Show only the tests whose list rows are checked.
    void setShown(int index, bool shown);
    int testCount() const { return int(m_entries.size()); }

    PolarDeviationPlot* plot() const { return m_plot; }
    CircularFiguresModel* figuresModel() const { return m_figures; }
    DiagnosticsModel* diagnosticsModel() const { return m_diagnostics; }
    VerdictModel* verdictModel() const { return m_verdicts; }
    /// The verdict table (hidden while no test has a limit).
    QTableView* verdictTable() const { return m_verdictTable; }
    QTableView* diagnosticsTable() const { return m_diagnosticsTable; }
    QCheckBox* centreToggle() const { return m_centreToggle; }
    /// What is drawn over the tests: nothing, the tests with their fitted axis effects removed,
    /// or the fitted signature of one effect ("backlash of d2", "all axis effects").
    QComboBox* overlayChoice() const { return m_overlay; }
    QAction* importAction() const { return m_importAction; }
    QAction* exportPngAction() const { return m_exportPngAction; }
    QAction* exportPdfAction() const { return m_exportPdfAction; }

signals:
    void statusMessage(const QString& message);
    /// A test was imported from a file (the main window may store it).
    void traceImported(const hc::storage::CircularTestRecord& record);

protected:
    /// Narrow (a 1024 px window), the side tables keep the width their names and a before and an
    /// after value need, the plot what is left (down to its minimum).
    void resizeEvent(QResizeEvent* event) override;

private:
    /// The diagnostics table compact (short row names) only where the full ones do not fit.
    void updateDiagnosticsCompactness();
    CircularReportContent reportContent() const;
    void refresh();
    void updateOverlayChoices(const QList<CircularReportEntry>& shown);
    void appendOverlays(const QList<CircularReportEntry>& shown, QList<PolarSeries>& series) const;
    void importInteractively();
    void exportPngInteractively();
    void exportPdfInteractively();
    void report(const std::expected<void, QString>& result, const QString& success);

    QList<CircularReportEntry> m_entries;
    QPointer<core::Job<storage::CircularTestRecord>> m_reading;
    std::function<bool(const QString&)> m_importer;
    QString m_lastImportedPath;
    QList<bool> m_shown;
    PolarDeviationPlot* m_plot = nullptr;
    CircularFiguresModel* m_figures = nullptr;
    QTableView* m_table = nullptr;
    DiagnosticsModel* m_diagnostics = nullptr;
    QTableView* m_diagnosticsTable = nullptr;
    VerdictModel* m_verdicts = nullptr;
    QTableView* m_verdictTable = nullptr;
    QLabel* m_verdictCaption = nullptr;
    ProfileLookup m_profiles;
    QListWidget* m_list = nullptr;
    QCheckBox* m_centreToggle = nullptr;
    QComboBox* m_overlay = nullptr;
    QDoubleSpinBox* m_scale = nullptr;
    QAction* m_importAction = nullptr;
    QAction* m_exportPngAction = nullptr;
    QAction* m_exportPdfAction = nullptr;
    QString m_machineName;
    QString m_calibrationSummary;
    QSplitter* m_splitter = nullptr;
    int m_fullDiagnosticsWidth = 0; ///< what the table needs with full row names and units in the cells
    int m_sideWidth = 0; ///< what the side's figures table needs for a before and an after value
};

} // namespace hc::ui
