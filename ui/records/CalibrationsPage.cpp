#include "ui/records/CalibrationsPage.h"

#include "ui/ParameterText.h"
#include "model/ErrorParameters.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/ParameterFile.h"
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
#include <QLineEdit>
#include <QJsonObject>
#include <QMessageBox>
#include <QStandardPaths>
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
            {tr("State"), [](const C& c) { return stateText(c.state); }, [](const C& c) { return int(c.state); }, left},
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
    m_compensate->setIconText(tr("Compensate"));
    m_compensate->setToolTip(tr("Recompute a part program on the selected calibration's model"));
    m_compensate->setEnabled(false);
    connect(m_compensate, &QAction::triggered, this, &CalibrationsPage::compensateSelected);
    m_report = new QAction(tr("Export PDF &report…"), this);
    m_report->setObjectName(u"calibrationReportAction"_s);
    m_report->setIconText(tr("PDF report"));
    m_report->setToolTip(tr("Write the complete report of the selected calibration as a PDF file"));
    m_report->setEnabled(false);
    connect(m_report, &QAction::triggered, this, &CalibrationsPage::exportReportSelected);
    auto* tools = new QToolBar(this);
    tools->setObjectName(u"calibrationsToolBar"_s);
    // Text only, with the short labels (iconText); the context menu and the File menu keep the
    // full names, the tooltips say what each does.
    tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
    addCalibrationActions(tools);
    tools->addAction(m_report);
    m_browser->table()->addAction(m_report);
    m_compare = new QAction(tr("Compare &with…"), this);
    m_compare->setObjectName(u"compareAction"_s);
    m_compare->setIconText(tr("Compare"));
    m_compare->setToolTip(tr("Compare what the selected calibration and another one predict over the workspace"));
    m_compare->setEnabled(false);
    connect(m_compare, &QAction::triggered, this, [this]() { compareSelected(); });
    tools->addAction(m_compare);
    m_browser->table()->addAction(m_compare);
    m_browser->table()->setContextMenuPolicy(Qt::ActionsContextMenu);
    layout->addWidget(tools);
    layout->addWidget(m_browser);
    connect(m_browser, &RecordBrowser::currentRowChanged, this, &CalibrationsPage::showDetail);
    connect(m_browser, &RecordBrowser::currentRowChanged, this, &CalibrationsPage::updateActions);
    // A double-click opens the calibration in the wizard, as it does a session (Calibrate…).
    connect(m_browser->table(), &QAbstractItemView::doubleClicked, this, &CalibrationsPage::openSelected);

    // The questions the actions ask; tests replace them.
    m_askPath = [this](const QString& suggested) -> std::optional<QString> {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export parameter file"), suggested, tr("Parameter files (*.json)"));
        return path.isEmpty() ? std::nullopt : std::optional(path);
    };
    m_askTest = [this](const QList<storage::CircularTestRecord>& candidates) -> std::optional<qint64> {
        QStringList items;
        for (const auto& t : candidates)
            items << tr("Test %1: %2, %3, G %4").arg(t.id).arg(t.label, formatWhen(t.created), formatMicrometres(t.figures.G_um));
        bool ok = false;
        const QString chosen = QInputDialog::getItem(this, tr("Verify with a trace"),
                                                     tr("The circular test measured with this calibration's compensation:"), items, 0, false, &ok);
        const auto index = items.indexOf(chosen);
        return ok && index >= 0 ? std::optional(candidates[index].id) : std::nullopt;
    };
    m_askReason = [this]() -> std::optional<QString> {
        bool ok = false;
        const QString reason = QInputDialog::getText(this, tr("Mark rejected"), tr("Why is this calibration rejected?"), QLineEdit::Normal,
                                                     QString(), &ok);
        return ok ? std::optional(reason) : std::nullopt;
    };
}

void CalibrationsPage::addCalibrationActions(QToolBar* tools)
{
    m_open = new QAction(tr("&Open in wizard…"), this);
    m_open->setObjectName(u"openInWizardAction"_s);
    m_open->setIconText(tr("Open"));
    m_open->setToolTip(tr("Continue the selected calibration in the guided calibration at its next step (also: double-click)"));
    connect(m_open, &QAction::triggered, this, &CalibrationsPage::openSelected);
    m_exportParameters = new QAction(tr("&Export parameter file…"), this);
    m_exportParameters->setObjectName(u"exportParametersAction"_s);
    m_exportParameters->setIconText(tr("Parameter file"));
    m_exportParameters->setToolTip(tr("Write the selected calibration's parameter file (hybridcal-params/1) for the controller"));
    connect(m_exportParameters, &QAction::triggered, this, &CalibrationsPage::exportSelected);
    m_verify = new QAction(tr("&Verify with a trace…"), this);
    m_verify->setObjectName(u"verifyAction"_s);
    m_verify->setIconText(tr("Verify"));
    m_verify->setToolTip(tr("Link a stored circular test, measured with the compensation loaded, to the selected calibration"));
    connect(m_verify, &QAction::triggered, this, &CalibrationsPage::verifySelected);
    m_reject = new QAction(tr("Mark &rejected…"), this);
    m_reject->setObjectName(u"rejectAction"_s);
    m_reject->setIconText(tr("Reject"));
    m_reject->setToolTip(tr("Reject the selected calibration, saying why; it can no longer be exported or verified"));
    connect(m_reject, &QAction::triggered, this, &CalibrationsPage::rejectSelected);
    for (QAction* action : {m_open, m_exportParameters, m_compensate, m_verify, m_reject}) {
        action->setEnabled(false);
        tools->addAction(action);
        m_browser->table()->addAction(action);
    }
}

void CalibrationsPage::setPrompts(std::function<std::optional<QString>(const QString&)> parameterPath,
                                  std::function<std::optional<qint64>(const QList<storage::CircularTestRecord>&)> test,
                                  std::function<std::optional<QString>()> reason)
{
    m_askPath = std::move(parameterPath);
    m_askTest = std::move(test);
    m_askReason = std::move(reason);
}

QString CalibrationsPage::stateText(storage::CalibrationState state)
{
    using S = storage::CalibrationState;
    switch (state) {
    case S::Measured: return tr("measured");
    case S::Identified: return tr("identified");
    case S::CompensationExported: return tr("compensation exported");
    case S::Verified: return tr("verified");
    case S::Rejected: return tr("rejected");
    }
    return {};
}

void CalibrationsPage::updateActions()
{
    const auto record = selectedRecord();
    const bool listed = record.has_value();
    const bool open = listed && record->state != storage::CalibrationState::Rejected;
    m_open->setEnabled(open);
    m_compensate->setEnabled(open);
    m_exportParameters->setEnabled(open);
    m_verify->setEnabled(open);
    m_reject->setEnabled(open);
    m_report->setEnabled(listed && !m_location.isEmpty() && !m_reportJob);
    m_compare->setEnabled(listed && m_model->rowCount() > 1);
}

QAction* CalibrationsPage::nextStepAction(int row) const
{
    const auto record = recordAt(row);
    if (!record)
        return nullptr;
    switch (storage::nextStep(record->state)) {
    case storage::NextStep::ExportCompensation: return m_exportParameters;
    case storage::NextStep::Verify: return m_verify;
    case storage::NextStep::Identify:
    case storage::NextStep::Review: return nullptr;
    }
    return nullptr;
}

void CalibrationsPage::openSelected()
{
    if (const auto record = selectedRecord())
        emit openRequested(record->id);
}

int CalibrationsPage::rowOf(qint64 calibrationId) const
{
    for (int row = 0; row < m_model->rowCount(); ++row)
        if (m_model->record(row).id == calibrationId)
            return row;
    return -1;
}

std::expected<void, QString> CalibrationsPage::changed(qint64 calibrationId, const QString& message)
{
    if (auto reloaded = reload(); !reloaded)
        return reloaded;
    if (const int row = rowOf(calibrationId); row >= 0)
        m_browser->selectSourceRow(row);
    updateActions();
    emit calibrationChanged(calibrationId);
    emit statusMessage(message);
    return {};
}

int CalibrationsPage::selectedRow() const { return m_browser->currentSourceRow(); }

std::expected<storage::CalibrationRecord, QString> CalibrationsPage::recordAt(int row) const
{
    if (!m_db || row < 0 || row >= m_model->rowCount())
        return std::unexpected(tr("no calibration is selected"));
    return m_model->record(row);
}

void CalibrationsPage::guarded(const QString& title, const QString& failure, const std::function<Outcome(int row)>& act)
{
    const int row = selectedRow();
    if (!recordAt(row))
        return; // nothing selected: the actions are off
    const Outcome outcome = act(row);
    if (outcome && !*outcome)
        QMessageBox::warning(this, title, tr("%1: %2").arg(failure, outcome->error()));
}

std::expected<void, QString> CalibrationsPage::exportParameters(int row, const QString& path)
{
    const auto record = recordAt(row);
    if (!record)
        return std::unexpected(record.error());
    const storage::CalibrationRecord& c = *record;
    // A rejected calibration's file is not written: refused before anything is.
    if (const auto allowed = storage::transition(c.id, c.state, storage::CalibrationEvent::CompensationExported); !allowed)
        return std::unexpected(allowed.error());
    storage::ParameterFileContent content;
    content.values = c.estimate;
    content.uncertainty = c.sigma;
    if (const auto source = compensationSource(row))
        content.metadata.insert(u"profile"_s, source->profileName);
    content.metadata.insert(u"calibration_id"_s, c.id);
    content.metadata.insert(u"created"_s, c.created.toUTC().toString(Qt::ISODate));
    if (auto written = storage::writeParameterFile(path, content); !written)
        return std::unexpected(written.error().toString());
    const auto applied = storage::CalibrationRepository(*m_db).apply(c.id, storage::CalibrationEvent::CompensationExported);
    if (!applied)
        return std::unexpected(tr("%1 was written, but the calibration's state was not stored: %2")
                                   .arg(QDir::toNativeSeparators(path), applied.error().toString()));
    return changed(c.id, tr("Parameter file of calibration %1 written to %2.").arg(c.id).arg(QDir::toNativeSeparators(path)));
}

std::expected<QList<storage::CircularTestRecord>, QString> CalibrationsPage::verificationCandidates(int row) const
{
    const auto record = recordAt(row);
    if (!record)
        return std::unexpected(record.error());
    const storage::CalibrationRecord& c = *record;
    const auto session = storage::SessionRepository(*m_db).get(c.sessionId);
    if (!session)
        return std::unexpected(session.error().toString());
    const auto tests = storage::CircularTestRepository(*m_db).list(session->profileId);
    if (!tests)
        return std::unexpected(tests.error().toString());
    QList<storage::CircularTestRecord> out;
    for (auto it = tests->crbegin(); it != tests->crend(); ++it)
        if (!it->calibrationId || *it->calibrationId == c.id)
            out << *it;
    return out;
}

std::expected<void, QString> CalibrationsPage::verifyWith(int row, qint64 testId)
{
    const auto record = recordAt(row);
    if (!record)
        return std::unexpected(record.error());
    const qint64 id = record->id;
    if (auto linked = storage::CircularTestRepository(*m_db).linkToCalibration(testId, id); !linked)
        return std::unexpected(linked.error().toString());
    return changed(id, tr("Circular test %1 verifies calibration %2.").arg(testId).arg(id));
}

std::expected<void, QString> CalibrationsPage::reject(int row, const QString& reason)
{
    const auto record = recordAt(row);
    if (!record)
        return std::unexpected(record.error());
    const qint64 id = record->id;
    if (auto applied = storage::CalibrationRepository(*m_db).apply(id, storage::CalibrationEvent::Rejected, reason); !applied)
        return std::unexpected(applied.error().toString());
    return changed(id, tr("Calibration %1 is rejected.").arg(id));
}

void CalibrationsPage::exportSelected()
{
    guarded(tr("Export parameter file"), tr("The parameter file was not exported"), [this](int row) -> Outcome {
        if (!m_askPath)
            return std::nullopt;
        const QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
        const auto path = m_askPath(QDir(folder).filePath(u"calibration-%1.json"_s.arg(m_model->record(row).id)));
        if (!path)
            return std::nullopt;
        return exportParameters(row, *path);
    });
}

void CalibrationsPage::verifySelected()
{
    guarded(tr("Verify with a trace"), tr("The calibration was not verified"), [this](int row) -> Outcome {
        if (!m_askTest)
            return std::nullopt;
        const auto candidates = verificationCandidates(row);
        if (!candidates)
            return std::unexpected(candidates.error());
        if (candidates->isEmpty()) {
            QMessageBox::information(this, tr("Verify with a trace"),
                                     tr("No stored circular test of this machine is free to verify it. Import the trace measured with the "
                                        "compensation loaded (File → Import circular-test trace…), then verify again."));
            return std::nullopt;
        }
        const auto test = m_askTest(*candidates);
        if (!test)
            return std::nullopt;
        return verifyWith(row, *test);
    });
}

void CalibrationsPage::rejectSelected()
{
    guarded(tr("Mark rejected"), tr("The calibration was not rejected"), [this](int row) -> Outcome {
        if (!m_askReason)
            return std::nullopt;
        const auto reason = m_askReason();
        if (!reason)
            return std::nullopt;
        return reject(row, *reason);
    });
}

std::expected<CompensationSource, QString> CalibrationsPage::compensationSource(int row) const
{
    const auto record = recordAt(row);
    if (!record)
        return std::unexpected(record.error());
    const storage::CalibrationRecord& c = *record;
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
    guarded(tr("Compensate a program"), tr("The calibration cannot be used"), [this](int row) -> Outcome {
        auto source = compensationSource(row);
        if (!source)
            return std::unexpected(source.error());
        auto* dialog = new CompensateDialog(std::move(*source), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->open();
        return std::expected<void, QString>();
    });
}

void CalibrationsPage::exportReportSelected()
{
    const auto record = selectedRecord();
    if (!record)
        return;
    const qint64 id = record->id;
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
        m_report->setEnabled(selectedRecord().has_value());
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
    const auto record = selectedRecord();
    if (!record || m_location.isEmpty())
        return;
    const storage::CalibrationRecord& a = *record;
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
    html += c.state == storage::CalibrationState::Rejected
                ? tr("<p><b>State:</b> rejected (%1).</p>").arg(c.stateReason.toHtmlEscaped())
                : tr("<p><b>State:</b> %1.</p>").arg(stateText(c.state));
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
