#include "ui/records/CalibrationsPage.h"

#include "ui/ParameterText.h"
#include "model/ErrorParameters.h"
#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "ui/RecordBrowser.h"
#include "ui/compensation/CompensateDialog.h"
#include "ui/history/ComparisonDialog.h"
#include "ui/records/RecordFormat.h"
#include "ui/report/CalibrationReport.h"

#include "core/CalibrationReportData.h"

#include <QAction>
#include <QDir>
#include <QFileDialog>
#include <QStandardPaths>
#include <QInputDialog>
#include <QMessageBox>
#include <QTableView>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
QString fromView(std::string_view text, bool utf8 = true)
{
    return utf8 ? QString::fromUtf8(text.data(), qsizetype(text.size())) : QString::fromLatin1(text.data(), qsizetype(text.size()));
}
} // namespace

CalibrationsPage::CalibrationsPage(QWidget* parent) : QWidget(parent)
{
    using C = storage::CalibrationRecord;
    const Qt::Alignment left = Qt::AlignLeft | Qt::AlignVCenter;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    m_model = new CalibrationTableModel(
        {
            {tr("Id"), [](const C& c) { return QString::number(c.id); }, [](const C& c) { return c.id; }, right},
            {tr("Machine"), [this](const C& c) { return machineOf(c); }, {}, left},
            {tr("Session"), [](const C& c) { return QString::number(c.sessionId); }, [](const C& c) { return c.sessionId; }, right},
            {tr("Created"), [](const C& c) { return formatWhen(c.created); }, [](const C& c) { return c.created; }, left},
            {tr("Rank 1 / 2"), [](const C& c) { return u"%1 / %2"_s.arg(c.stage1Rank).arg(c.stage2Rank); }, [](const C& c) { return c.stage1Rank; },
             right},
            {tr("Residual 1"), [](const C& c) { return formatMicrometres(c.stage1ResidualRmsUm); }, [](const C& c) { return c.stage1ResidualRmsUm; },
             right},
            {tr("Residual 2"), [](const C& c) { return formatMicrometres(c.stage2ResidualRmsUm); }, [](const C& c) { return c.stage2ResidualRmsUm; },
             right},
            {tr("Version"), [](const C& c) { return c.softwareVersion; }, {}, left},
        },
        this);
    m_detail = new QTextBrowser;
    m_detail->setObjectName(u"calibrationDetail"_s);
    m_browser = new RecordBrowser(m_model, m_detail, this);
    m_browser->enableMachineAndDateFilters(1, 3);
    m_browser->setCountCaption(tr("Calibrations"));
    m_browser->setEmptyText(tr("<p><b>No calibration yet.</b></p><p>Run Calibration → Guided calibration…: it plans the poses, "
                               "acquires or imports the session, identifies the errors and stores the calibration here.</p>"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_compensate = new QAction(tr("&Compensate a program…"), this);
    m_compensate->setObjectName(u"compensateAction"_s);
    m_compensate->setToolTip(tr("Recompute a part program on the selected calibration's model"));
    m_compensate->setEnabled(false);
    connect(m_compensate, &QAction::triggered, this, &CalibrationsPage::compensateSelected);
    m_report = new QAction(tr("Export PDF &report…"), this);
    m_report->setObjectName(u"calibrationReportAction"_s);
    m_report->setToolTip(tr("Write the complete report of the selected calibration as a PDF file"));
    m_report->setEnabled(false);
    connect(m_report, &QAction::triggered, this, &CalibrationsPage::exportReportSelected);
    auto* tools = new QToolBar(this);
    tools->setObjectName(u"calibrationsToolBar"_s);
    tools->addAction(m_compensate);
    tools->addAction(m_report);
    m_browser->table()->addAction(m_compensate);
    m_browser->table()->addAction(m_report);
    m_compare = new QAction(tr("Compare &with…"), this);
    m_compare->setObjectName(u"compareAction"_s);
    m_compare->setToolTip(tr("Compare what the selected calibration and another one predict over the workspace"));
    m_compare->setEnabled(false);
    connect(m_compare, &QAction::triggered, this, [this]() { compareSelected(); });
    tools->addAction(m_compare);
    m_browser->table()->addAction(m_compare);
    m_browser->table()->setContextMenuPolicy(Qt::ActionsContextMenu);
    layout->addWidget(tools);
    layout->addWidget(m_browser);
    connect(m_browser, &RecordBrowser::currentRowChanged, this, &CalibrationsPage::showDetail);
    connect(m_browser, &RecordBrowser::currentRowChanged, this,
            [this](int row) {
                const bool selected = m_db && row >= 0 && row < m_model->rowCount();
                m_compensate->setEnabled(selected);
                m_report->setEnabled(selected && !m_location.isEmpty() && !m_reportJob);
                m_compare->setEnabled(selected && m_model->rowCount() > 1);
            });
}

std::expected<CompensationSource, QString> CalibrationsPage::compensationSource(int row) const
{
    if (!m_db || row < 0 || row >= m_model->rowCount())
        return std::unexpected(tr("no calibration is selected"));
    const auto& c = m_model->record(row);
    const auto session = storage::SessionRepository(*m_db).get(c.sessionId);
    if (!session)
        return std::unexpected(session.error().toString());
    const auto profile = storage::ProfileRepository(*m_db).get(session->profileId);
    if (!profile)
        return std::unexpected(profile.error().toString());
    CompensationSource source;
    source.model = model::Machine{profile->geometry, c.estimate};
    if (session->source.kind == storage::SessionSource::Kind::Simulated)
        source.truth = session->source.truth;
    source.profileName = profile->name;
    source.calibrationLabel = tr("calibration %1").arg(c.id);
    return source;
}

void CalibrationsPage::compensateSelected()
{
    auto source = compensationSource(m_browser->currentSourceRow());
    if (!source) {
        QMessageBox::warning(this, tr("Compensate a program"), tr("The calibration cannot be used: %1").arg(source.error()));
        return;
    }
    auto* dialog = new CompensateDialog(std::move(*source), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

void CalibrationsPage::exportReportSelected()
{
    const int row = m_browser->currentSourceRow();
    if (!m_db || row < 0 || row >= m_model->rowCount())
        return;
    const qint64 id = m_model->record(row).id;
    const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    const QString suggested = QDir(docs).filePath(tr("calibration-%1-report.pdf").arg(id));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export PDF report"), suggested, tr("PDF files (*.pdf)"));
    if (!path.isEmpty())
        exportReport(id, path);
}

void CalibrationsPage::exportReport(qint64 id, const QString& path)
{
    if (m_location.isEmpty() || m_reportJob) {
        const QString why = m_reportJob ? tr("a report is being written already") : tr("no database is open");
        emit statusMessage(tr("The report was not written: %1.").arg(why));
        emit reportFinished(path, why);
        return;
    }
    auto* job = core::makeCalibrationReportJob({m_location, id}, this);
    m_reportJob = job;
    m_report->setEnabled(false);
    auto done = [this, job, path](const QString& error) {
        job->deleteLater();
        m_reportJob = nullptr;
        const int row = m_browser->currentSourceRow();
        m_report->setEnabled(m_db && row >= 0 && row < m_model->rowCount());
        emit statusMessage(error.isEmpty() ? tr("Report written to %1").arg(QDir::toNativeSeparators(path))
                                           : tr("The report was not written: %1").arg(error));
        emit reportFinished(path, error);
    };
    connect(job, &core::JobBase::succeeded, this, [job, path, done]() {
        // The pages are drawn here, on the UI thread: the plots are widgets.
        const auto written = writeCalibrationReportPdf(path, *job->result());
        done(written ? QString() : written.error());
    });
    connect(job, &core::JobBase::failed, this, [done](const QString& message) { done(message); });
    connect(job, &core::JobBase::canceled, this, [done]() { done(tr("canceled")); });
    emit statusMessage(tr("Writing the report of calibration %1…").arg(id));
    job->start();
}

void CalibrationsPage::compareSelected(qint64 otherId)
{
    const int row = m_browser->currentSourceRow();
    if (!m_db || m_location.isEmpty() || row < 0 || row >= m_model->rowCount())
        return;
    const storage::CalibrationRecord& a = m_model->record(row);
    if (otherId == 0) {
        QStringList choices;
        QList<qint64> ids;
        for (const storage::CalibrationRecord& c : m_model->records())
            if (c.id != a.id) {
                choices << tr("Calibration %1 (%2, %3)").arg(c.id).arg(machineOf(c), formatWhen(c.created));
                ids << c.id;
            }
        bool ok = false;
        const QString chosen = QInputDialog::getItem(this, tr("Compare with…"), tr("Compare calibration %1 with:").arg(a.id), choices, 0, false, &ok);
        if (!ok || !choices.contains(chosen))
            return;
        otherId = ids[choices.indexOf(chosen)];
    }
    auto* dialog = new ComparisonDialog(m_location, a.id, otherId, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

std::expected<void, QString> CalibrationsPage::reload()
{
    if (!m_db)
        return {};
    auto sessions = storage::SessionRepository(*m_db).list();
    if (!sessions)
        return std::unexpected(sessions.error().toString());
    m_machineOfSession.clear();
    for (const storage::SessionSummary& s : *sessions)
        m_machineOfSession.insert(s.id, s.profileName);
    auto calibrations = storage::CalibrationRepository(*m_db).list();
    if (!calibrations)
        return std::unexpected(calibrations.error().toString());
    m_model->setRecords(*calibrations);
    return {};
}

QString CalibrationsPage::summary(const storage::CalibrationRecord& c)
{
    // Stage 1 identifies the serial and centre parameters (Eq. 13), stage 2 the legs (Eq. 12).
    return tr("Calibration %1 of session %2 (%3): stage 1 rank %4 of %5, residual %6 RMS; stage 2 rank %7 of %8, residual %9 RMS.")
        .arg(c.id)
        .arg(c.sessionId)
        .arg(formatWhen(c.created))
        .arg(c.stage1Rank)
        .arg(model::kStage1Count)
        .arg(formatMicrometres(c.stage1ResidualRmsUm))
        .arg(c.stage2Rank)
        .arg(model::kLegCount)
        .arg(formatMicrometres(c.stage2ResidualRmsUm));
}

void CalibrationsPage::showDetail(int row)
{
    if (row < 0 || row >= m_model->rowCount()) {
        m_detail->clear();
        return;
    }
    const auto& c = m_model->record(row);
    QString html = tr("<h3>Calibration %1 of session %2</h3><p>Stage 1 rank %3 of %4, residual %5 RMS; stage 2 rank %6 of %7, "
                      "residual %8 RMS. HybridCal %9.</p>")
                       .arg(c.id)
                       .arg(c.sessionId)
                       .arg(c.stage1Rank)
                       .arg(model::kStage1Count)
                       .arg(formatMicrometres(c.stage1ResidualRmsUm))
                       .arg(c.stage2Rank)
                       .arg(model::kLegCount)
                       .arg(formatMicrometres(c.stage2ResidualRmsUm))
                       .arg(c.softwareVersion.toHtmlEscaped());
    html += tr("<table cellspacing=0 cellpadding=3><tr><th align=left>Parameter</th><th align=right>Estimate</th><th align=right>1σ</th><th "
               "align=left>Meaning</th></tr>");
    const auto catalogue = model::parameterCatalogue();
    for (int i = 0; i < int(catalogue.size()); ++i) {
        const auto& info = catalogue[i];
        html += u"<tr><td>%1</td><td align=right>%2 %4</td><td align=right>± %3 %4</td><td>%5</td></tr>"_s
                    .arg(fromView(info.name, false))
                    .arg(c.estimate.at(i), 0, 'f', 2)
                    .arg(c.sigma.at(i), 0, 'f', 2)
                    .arg(fromView(model::unitSymbol(info.unit)), parameterMeaning(info).toHtmlEscaped());
    }
    html += u"</table>"_s;
    m_detail->setHtml(html);
}

} // namespace hc::ui
