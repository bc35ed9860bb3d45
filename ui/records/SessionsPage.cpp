#include "ui/records/SessionsPage.h"

#include "storage/Database.h"
#include "storage/SessionRepository.h"
#include "ui/RecordBrowser.h"
#include "ui/records/RecordFormat.h"

#include <QAction>
#include <QTableView>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

SessionsPage::SessionsPage(QWidget* parent) : QWidget(parent)
{
    using S = storage::SessionSummary;
    const Qt::Alignment left = Qt::AlignLeft | Qt::AlignVCenter;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    const QString notCalibrated = tr("no");
    m_model = new SessionTableModel(
        {
            {tr("Id"), [](const S& s) { return QString::number(s.id); }, [](const S& s) { return s.id; }, right},
            {tr("Profile"), [](const S& s) { return s.profileName; }, {}, left},
            {tr("Created"), [](const S& s) { return formatWhen(s.created); }, [](const S& s) { return s.created; }, left},
            {tr("Operator"), [](const S& s) { return s.operatorName; }, {}, left},
            {tr("Source"), [](const S& s) { return s.source; }, {}, left},
            {tr("Poses"), [](const S& s) { return QString::number(s.measurements); }, [](const S& s) { return s.measurements; }, right},
            {tr("Calibrated"), [notCalibrated](const S& s) { return s.latestCalibrationAt ? formatWhen(*s.latestCalibrationAt) : notCalibrated; },
             [](const S& s) { return s.latestCalibrationAt.value_or(QDateTime()); }, left},
        },
        this);
    m_detail = new QTextBrowser;
    m_detail->setObjectName(u"sessionDetail"_s);
    m_browser = new RecordBrowser(m_model, m_detail, this);
    m_browser->enableMachineAndDateFilters(1, 2);
    m_browser->setCountCaption(tr("Sessions"));
    m_browser->setEmptyText(tr("<p><b>No measurement session yet.</b></p><p>A session is the ball-bar readings of one calibration. "
                               "Import one (File → Import session…) or measure one with Calibration → Guided calibration…</p>"));
    m_calibrate = new QAction(tr("&Calibrate…"), this);
    m_calibrate->setObjectName(u"calibrateSessionAction"_s);
    m_calibrate->setToolTip(tr("Identify the errors of the selected session in the guided calibration"));
    m_calibrate->setEnabled(false);
    connect(m_calibrate, &QAction::triggered, this, [this]() {
        const int row = m_browser->currentSourceRow();
        if (row >= 0 && row < m_model->rowCount())
            emit calibrateRequested(m_model->record(row).id);
    });
    auto* tools = new QToolBar(this);
    tools->setObjectName(u"sessionsToolBar"_s);
    tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
    tools->addAction(m_calibrate);
    m_browser->table()->addAction(m_calibrate);
    m_browser->table()->setContextMenuPolicy(Qt::ActionsContextMenu);
    connect(m_browser->table(), &QAbstractItemView::doubleClicked, m_calibrate, &QAction::trigger);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tools);
    layout->addWidget(m_browser);
    connect(m_browser, &RecordBrowser::currentRowChanged, this, &SessionsPage::showDetail);
    connect(m_browser, &RecordBrowser::currentRowChanged, this,
            [this](int row) { m_calibrate->setEnabled(m_db && row >= 0 && row < m_model->rowCount()); });
}

std::expected<void, QString> SessionsPage::reload()
{
    if (!m_db)
        return {};
    auto sessions = storage::SessionRepository(*m_db).list();
    if (!sessions)
        return std::unexpected(sessions.error().toString());
    m_model->setRecords(*sessions);
    return {};
}

void SessionsPage::showDetail(int row)
{
    if (row < 0 || row >= m_model->rowCount() || !m_db) {
        m_detail->clear();
        return;
    }
    auto session = storage::SessionRepository(*m_db).get(m_model->record(row).id);
    if (!session) {
        m_detail->setPlainText(session.error().toString());
        return;
    }
    QString html = tr("<h3>Session %1 — %2</h3>").arg(session->id).arg(session->profileName.toHtmlEscaped());
    html += tr("<p>Ball-bar centre (%1, %2, %3) mm, bar %4, operator %5, %6 poses.</p>")
                .arg(session->centre.x())
                .arg(session->centre.y())
                .arg(session->centre.z())
                .arg(session->barLengthMm > 0 ? formatMillimetres(session->barLengthMm, 3) : tr("not recorded"))
                .arg(session->operatorName.isEmpty() ? tr("not recorded") : session->operatorName.toHtmlEscaped())
                .arg(session->rows.size());
    html += tr("<table border=0 cellspacing=0 cellpadding=3><tr><th>#</th><th>θ1 (°)</th><th>θ2 (°)</th><th>t3 (mm)</th><th>θ4 (°)</th>"
               "<th>θ5 (°)</th><th>length (mm)</th><th></th></tr>");
    int n = 0;
    for (const auto& r : session->rows) {
        const auto& e = r.measurement.encodersDeg;
        html += u"<tr><td align=right>%1</td><td align=right>%2</td><td align=right>%3</td><td align=right>%4</td><td align=right>%5</td>"
                 "<td align=right>%6</td><td align=right>%7</td><td>%8</td></tr>"_s.arg(++n)
                    .arg(e[0], 0, 'f', 4)
                    .arg(e[1], 0, 'f', 4)
                    .arg(e[2], 0, 'f', 4)
                    .arg(e[3], 0, 'f', 4)
                    .arg(e[4], 0, 'f', 4)
                    .arg(r.measurement.length, 0, 'f', 5)
                    .arg(r.excluded ? tr("excluded: %1").arg(r.excludedReason.toHtmlEscaped()) : QString());
    }
    html += u"</table>"_s;
    m_detail->setHtml(html);
}

} // namespace hc::ui
