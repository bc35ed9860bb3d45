#pragma once

#include "core/HistoryJob.h"
#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QPointF>
#include <QPointer>
#include <QWidget>

#include <expected>

class QComboBox;
class QCustomPlot;
class QLabel;
class QTableView;

namespace hc::ui {

/// One line of a machine's timeline: a session, a calibration or a circular test.
struct HistoryEntry {
    enum class Kind { Session, Calibration, CircularTest };
    Kind kind = Kind::Session;
    qint64 id = 0;
    QDateTime created;
    QString summary;
};
using HistoryTableModel = RecordTableModel<HistoryEntry>;

/// A machine profile's history (issue 12): its sessions, calibrations and circular tests in date
/// order, and trend plots over time of the tests' ISO 230-4 figures (G, G(b), H) and of their
/// diagnostic figures, with the profile's tolerance lines; before and after tests distinguished.
/// The diagnostics of the stored traces are computed by a core::HistoryJob, never here.
class HistoryPage final : public QWidget {
    Q_OBJECT
public:
    /// The diagnostic figure the lower plot shows.
    enum class Figure { Backlash, Lag, Cyclic, Plane };

    explicit HistoryPage(QWidget* parent = nullptr);

    /// Where the history job opens its own connection (empty: no database).
    void setDatabaseLocation(const QString& location) { m_location = location; }
    /// The profiles to choose from (id, name), keeping the chosen one when it remains.
    void setProfiles(const QList<QPair<qint64, QString>>& profiles);
    qint64 currentProfileId() const;
    void selectProfile(qint64 id);
    /// Read the chosen profile's history on a worker; historyShown() follows, or statusMessage().
    void reload();
    /// Show a history (what the job delivers).
    void setHistory(const core::MachineHistory& history);
    void setFigure(Figure figure);

    HistoryTableModel* model() const { return m_model; }
    /// The plotted points of a series (x: seconds since the epoch), by its legend name, e.g.
    /// "G before", "H after", "backlash d1 after"; and the tolerance lines drawn (name → value).
    QList<QPointF> series(const QString& name) const;
    QStringList seriesNames() const;
    QList<QPair<QString, double>> toleranceLines() const;
    QCustomPlot* figuresPlot() const { return m_figures; }
    QCustomPlot* diagnosticsPlot() const { return m_diagnostics; }

signals:
    void statusMessage(const QString& text);
    void historyShown();

private:
    void plotFigures();
    void plotDiagnostics();

    QString m_location;
    QPointer<core::HistoryJob> m_job;
    core::MachineHistory m_history;
    QComboBox* m_profile = nullptr;
    QComboBox* m_figure = nullptr;
    QLabel* m_caption = nullptr;
    HistoryTableModel* m_model = nullptr;
    QTableView* m_table = nullptr;
    QCustomPlot* m_figures = nullptr;
    QCustomPlot* m_diagnostics = nullptr;
    QList<QPair<QString, double>> m_lines;
};

} // namespace hc::ui
