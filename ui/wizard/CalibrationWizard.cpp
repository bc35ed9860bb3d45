#include "ui/wizard/CalibrationWizard.h"

#include "ui/wizard/AcquirePage.h"
#include "ui/wizard/IdentifyPage.h"
#include "ui/wizard/PlanPage.h"
#include "ui/wizard/ReviewPage.h"
#include "ui/wizard/SavePage.h"
#include "ui/wizard/SetupPage.h"
#include "ui/wizard/VerifyPage.h"
#include "core/CalibrationReportData.h"
#include "core/ReportJson.h"
#include "storage/CalibrationLifecycle.h"
#include "storage/Database.h"
#include "storage/SessionRepository.h"

#include "ui/HelpBrowser.h"

#include <QKeySequence>
#include <QMessageBox>
#include <QShortcut>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

CalibrationWizard::CalibrationWizard(const QList<storage::MachineProfile>& profiles, storage::Database* db, QWidget* parent)
    : QWizard(parent), m_profiles(profiles), m_db(db), m_databaseLocation(db ? db->location() : QString())
{
    setWindowTitle(tr("Guided calibration"));
    setObjectName(u"CalibrationWizard"_s);
    setWizardStyle(QWizard::ModernStyle);
    setOption(QWizard::NoBackButtonOnLastPage, false);
    // Context help: the Help button and F1 open the manual at the page's section.
    setOption(QWizard::HaveHelpButton, true);
    setButtonText(QWizard::HelpButton, tr("&Help"));
    connect(this, &QWizard::helpRequested, this, &CalibrationWizard::showHelp);
    auto* f1 = new QShortcut(QKeySequence::HelpContents, this);
    connect(f1, &QShortcut::activated, this, &CalibrationWizard::showHelp);
    if (!m_profiles.isEmpty())
        m_state.profile = m_profiles.first();
    setPage(Setup, new SetupPage(*this));
    setPage(Plan, new PlanPage(*this));
    setPage(Acquire, new AcquirePage(*this));
    m_identifyPage = new IdentifyPage(*this);
    setPage(Identify, m_identifyPage);
    setPage(Review, new ReviewPage(*this));
    m_verifyPage = new VerifyPage(*this);
    setPage(Verify, m_verifyPage);
    auto* save = new SavePage(*this, m_verifyPage->viewer());
    setPage(Save, save);
    connect(save, &SavePage::saved, this, &CalibrationWizard::saved);
    resize(1100, 760);
}

QString CalibrationWizard::helpTopic(int pageId)
{
    switch (pageId) {
    case Setup: return u"workflow.html#setup"_s;
    case Plan: return u"workflow.html#plan"_s;
    case Acquire: return u"workflow.html#measure"_s;
    case Identify: return u"workflow.html#identify"_s;
    case Review: return u"workflow.html#review"_s;
    case Verify: return u"workflow.html#verify"_s;
    case Save: return u"workflow.html#save"_s;
    default: return u"workflow.html"_s;
    }
}

HelpBrowser* CalibrationWizard::helpBrowser() const
{
    return m_help.data();
}

void CalibrationWizard::showHelp()
{
    if (!m_help) {
        m_help = new HelpBrowser(helpTopic(currentId()), this);
        m_help->setAttribute(Qt::WA_DeleteOnClose);
    } else {
        m_help->showPage(helpTopic(currentId()));
    }
    m_help->show();
    m_help->raise();
    m_help->activateWindow();
}

void CalibrationWizard::reject()
{
    if (m_state.hasUnsavedCalibration()) {
        const QString question = tr("The calibration has not been saved. Close the wizard and discard it?");
        const bool discard = m_confirm ? m_confirm(question)
                                       : QMessageBox::question(this, windowTitle(), question, QMessageBox::Discard | QMessageBox::Cancel,
                                                               QMessageBox::Cancel)
                                             == QMessageBox::Discard;
        if (!discard)
            return;
    }
    m_identifyPage->retireRunningJob();
    m_verifyPage->retireRunningJob();
    QWizard::reject();
}

void CalibrationWizard::refitExcluding(const std::vector<int>& rows)
{
    auto& excluded = m_state.identification.excludedRows;
    excluded.insert(excluded.end(), rows.begin(), rows.end());
    std::sort(excluded.begin(), excluded.end());
    excluded.erase(std::unique(excluded.begin(), excluded.end()), excluded.end());
    while (currentId() != Identify && currentId() > Identify)
        back();
    if (currentId() == Identify)
        m_identifyPage->start();
}

std::expected<void, QString> CalibrationWizard::openStoredSession(const storage::SessionRecord& record)
{
    const auto profile = std::find_if(m_profiles.begin(), m_profiles.end(), [&](const auto& p) { return p.id == record.profileId; });
    if (profile == m_profiles.end())
        return std::unexpected(tr("the machine profile of session %1 is not stored").arg(record.id));
    if (record.rows.isEmpty())
        return std::unexpected(tr("session %1 holds no measurement").arg(record.id));
    m_state.clearPlan();
    m_state.profile = *profile;
    m_state.centre = record.centre;
    m_state.barLengthMm = record.barLengthMm > 0 ? record.barLengthMm : m_state.barLengthMm;
    m_state.accuracyUm = profile->ballbar.accuracyUm;
    m_state.temperatureC = record.temperatureC;
    m_state.operatorName = record.operatorName;
    model::MeasurementSession session;
    session.centre = record.centre;
    session.nominalLength = record.barLengthMm;
    for (qsizetype i = 0; i < record.rows.size(); ++i) {
        session.measurements.push_back(record.rows[i].measurement);
        if (record.rows[i].excluded)
            m_state.identification.excludedRows.push_back(int(i) + 1);
    }
    m_state.session = std::move(session);
    m_state.source = record.source;
    m_state.sessionFromFile = record.planning.plan == u"imported"_s;
    m_state.storedSessionId = record.id;
    setStartId(Identify);
    return {};
}

std::expected<void, QString> CalibrationWizard::openStoredCalibration(const storage::CalibrationRecord& calibration)
{
    if (calibration.state == storage::CalibrationState::Rejected)
        return std::unexpected(tr("calibration %1 was rejected (%2); it cannot be continued").arg(calibration.id).arg(calibration.stateReason));
    if (!m_db)
        return std::unexpected(tr("no database is open"));
    // Its session, profile and tests as the report reads them (the before test, the linked ones).
    auto data = core::loadCalibrationReportData(*m_db, calibration.id);
    if (!data)
        return std::unexpected(data.error());
    auto summary = core::calibrationSummaryFromReportJson(calibration.reportJson);
    if (!summary)
        return std::unexpected(tr("the report of calibration %1 cannot be read: %2").arg(calibration.id).arg(summary.error()));
    if (auto opened = openStoredSession(data->session); !opened)
        return opened;
    // The stored estimates are the calibration (the report's per-stage numbers are for display).
    summary->estimate = calibration.estimate;
    summary->sigma = calibration.sigma;
    summary->excludedRows = m_state.identification.excludedRows;
    m_state.summary = std::move(*summary);
    m_state.savedSessionId = data->session.id;
    m_state.savedCalibrationId = calibration.id;
    m_state.reopenedState = calibration.state;
    // The tests it has: the one before (if any), then those that verify it.
    QList<storage::CircularTestRecord> tests;
    if (data->before)
        tests << *data->before;
    tests << data->after;
    m_verifyPage->showStoredTests(tests);
    m_state.storedTestCount = int(m_state.measuredTests.size());
    switch (storage::nextStep(calibration.state)) {
    case storage::NextStep::Identify:
    case storage::NextStep::ExportCompensation: setStartId(Review); break;
    case storage::NextStep::Verify: setStartId(Verify); break;
    case storage::NextStep::Review: setStartId(Save); break;
    }
    return {};
}

void CalibrationWizard::selectProfile(qint64 id)
{
    for (const auto& p : m_profiles)
        if (p.id == id)
            m_state.profile = p;
}

} // namespace hc::ui
