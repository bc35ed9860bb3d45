#pragma once

#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QWidget>

#include <expected>
#include <functional>

namespace hc::storage {
class Database;
}

namespace hc::ui {

class CircularReportViewer;
class RecordBrowser;

using CircularTestTableModel = RecordTableModel<storage::CircularTestRecord>;

/// The stored circular tests: their table and the report viewer of the selected ones (up to
/// four, e.g. before and after a calibration).
class CircularTestsPage final : public QWidget {
    Q_OBJECT
public:
    /// Tests shown together at most.
    static constexpr int kMaxShown = 4;

    explicit CircularTestsPage(QWidget* parent = nullptr);

    /// The database the page reads (not owned; null: none open).
    void setDatabase(storage::Database* database) { m_db = database; }
    std::expected<void, QString> reload();
    /// The machine named in a report, by profile id (the profiles page knows them).
    void setMachineNames(std::function<QString(qint64)> machineName) { m_machineName = std::move(machineName); }

    /// Show stored tests in the report viewer (loads their samples).
    std::expected<void, QString> openTests(const QList<qint64>& ids);

    CircularTestTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    CircularReportViewer* viewer() const { return m_viewer; }

signals:
    void statusMessage(const QString& text);
    /// The viewer's toolbar imported the trace file `path`; the owner stores it.
    void traceImported(const QString& path);

private:
    void openSelected();

    storage::Database* m_db = nullptr;
    CircularTestTableModel* m_model = nullptr;
    CircularReportViewer* m_viewer = nullptr;
    RecordBrowser* m_browser = nullptr;
    std::function<QString(qint64)> m_machineName;
};

} // namespace hc::ui
