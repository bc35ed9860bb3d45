#pragma once

#include "storage/Records.h"
#include "ui/RecordTableModel.h"

#include <QWidget>

#include <expected>

class QAction;
class QTextBrowser;

namespace hc::storage {
class Database;
}

namespace hc::ui {

class RecordBrowser;

using SessionTableModel = RecordTableModel<storage::SessionSummary>;

/// The measurement sessions: their table and, beside it, the selected session with its poses
/// and the lengths measured there.
class SessionsPage final : public QWidget {
    Q_OBJECT
public:
    explicit SessionsPage(QWidget* parent = nullptr);

    /// The database the page reads (not owned; null: none open).
    void setDatabase(storage::Database* database) { m_db = database; }
    std::expected<void, QString> reload();

    SessionTableModel* model() const { return m_model; }
    RecordBrowser* browser() const { return m_browser; }
    QTextBrowser* detail() const { return m_detail; }
    /// "Calibrate…": the guided calibration of the selected session, at its identify step
    /// (toolbar, context menu, double-click).
    QAction* calibrateAction() const { return m_calibrate; }

signals:
    void calibrateRequested(qint64 sessionId);

private:
    void showDetail(int row);

    storage::Database* m_db = nullptr;
    SessionTableModel* m_model = nullptr;
    QTextBrowser* m_detail = nullptr;
    RecordBrowser* m_browser = nullptr;
    QAction* m_calibrate = nullptr;
};

} // namespace hc::ui
