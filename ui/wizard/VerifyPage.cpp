#include "ui/wizard/VerifyPage.h"

#include "storage/CircularTestRepository.h"

#include "core/LinkAfterTestJob.h"
#include "core/VerificationJob.h"
#include "ui/CircularReportViewer.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <QLabel>
#include <QInputDialog>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

VerifyPage::VerifyPage(CalibrationWizard& wizard, QWidget* parent)
    : QWizardPage(parent), m_wizard(wizard), m_viewer(new CircularReportViewer(this))
{
    setTitle(tr("Verify with circular tests"));
    setSubTitle(tr("ISO 230-4 circular test before and after compensation, overlaid."));
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setObjectName(u"verifyStatus"_s);
    m_useStored = new QPushButton(tr("Use a &stored trace…"), this);
    m_useStored->setObjectName(u"useStoredTrace"_s);
    m_useStored->setToolTip(tr("A circular test already in the database, e.g. the test after compensation imported later"));
    connect(m_useStored, &QPushButton::clicked, this, [this]() {
        if (!m_wizard.database() || !m_askStored)
            return;
        const auto tests = storage::CircularTestRepository(*m_wizard.database()).list(m_wizard.state().profile.id);
        QList<storage::CircularTestRecord> free;
        if (tests)
            for (auto it = tests->crbegin(); it != tests->crend(); ++it)
                if (!it->calibrationId)
                    free << *it;
        if (free.isEmpty()) {
            m_status->setText(tr("No stored circular test of this machine is free to use."));
            return;
        }
        if (const auto chosen = m_askStored(free))
            if (auto used = useStoredTrace(*chosen); !used)
                showProblem(used.error());
    });
    m_askStored = [this](const QList<storage::CircularTestRecord>& candidates) -> std::optional<qint64> {
        QStringList items;
        for (const auto& t : candidates)
            items << tr("Test %1: %2").arg(t.id).arg(t.label);
        bool ok = false;
        const QString chosen = QInputDialog::getItem(this, tr("Use a stored trace"), tr("The stored circular test:"), items, 0, false, &ok);
        const auto index = items.indexOf(chosen);
        return ok && index >= 0 ? std::optional(candidates[index].id) : std::nullopt;
    };
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_status);
    layout->addWidget(m_useStored, 0, Qt::AlignLeft);
    layout->addWidget(m_viewer, 1);
    connect(m_viewer, &CircularReportViewer::traceImported, this, [this](const storage::CircularTestRecord& record) {
        auto& tests = m_wizard.state().measuredTests;
        tests.append(record);
        if (m_wizard.state().reopenedState) {
            m_status->setText(tr("Next links “%1” to calibration %2 as its test after compensation.")
                                  .arg(record.label)
                                  .arg(m_wizard.state().savedCalibrationId));
            return;
        }
        m_status->setText(tests.size() == 1 ? tr("Imported “%1” as the test before compensation. Import the test after "
                                                 "compensation to compare.")
                                                  .arg(record.label)
                                            : tr("Comparing “%1” (before) with “%2” (after).").arg(tests.first().label, tests.last().label));
    });
}

std::expected<void, QString> VerifyPage::useStoredTrace(qint64 testId)
{
    if (!m_wizard.database())
        return std::unexpected(tr("no database is open"));
    auto test = storage::CircularTestRepository(*m_wizard.database()).get(testId);
    if (!test)
        return std::unexpected(test.error().toString());
    if (test->profileId != m_wizard.state().profile.id)
        return std::unexpected(tr("circular test %1 was measured on another machine").arg(testId));
    if (test->calibrationId)
        return std::unexpected(tr("circular test %1 already verifies calibration %2").arg(testId).arg(*test->calibrationId));
    return m_viewer->addImportedTrace(*test, test->label);
}

void VerifyPage::showStoredTests(const QList<storage::CircularTestRecord>& tests)
{
    for (const auto& test : tests) {
        if (auto added = m_viewer->addTest(test); !added) {
            showProblem(added.error());
            continue;
        }
        m_wizard.state().measuredTests.append(test);
    }
}

void VerifyPage::showProblem(const QString& problem)
{
    m_status->setText(tr("<span style='color:#b00020'>%1</span>").arg(problem.toHtmlEscaped()));
}

bool VerifyPage::validatePage()
{
    // The link job has committed: the page may be left (it called next() itself).
    if (std::exchange(m_linked, false))
        return true;
    if (m_linkJob)
        return false; // still linking
    auto& s = m_wizard.state();
    if (!s.reopenedState || s.savedCalibrationId == 0 || s.measuredTests.size() <= s.storedTestCount)
        return true;
    if (!m_wizard.database() || m_wizard.databaseLocation().isEmpty()) {
        showProblem(tr("no database is open, so the after-test cannot be linked"));
        return false;
    }
    startLink();
    return false;
}

void VerifyPage::startLink()
{
    auto& s = m_wizard.state();
    // Analysed, stored and linked off the UI thread on the worker's own connection; the page
    // is left once the transaction has committed.
    core::LinkAfterTestParams params;
    params.databaseLocation = m_wizard.databaseLocation();
    params.profileId = s.profile.id;
    params.calibrationId = s.savedCalibrationId;
    params.tests = s.measuredTests.mid(s.storedTestCount);
    core::LinkAfterTestJob* job = core::makeLinkAfterTestJob(std::move(params), this);
    m_linkJob = job;
    setAddingTests(false);
    const int from = s.storedTestCount;
    const int count = int(s.measuredTests.size()) - from;
    const qint64 calibrationId = s.savedCalibrationId;
    connect(job, &core::JobBase::succeeded, this, [this, job, from, count, calibrationId]() {
        finishLink(job);
        auto& state = m_wizard.state();
        const QList<storage::CircularTestRecord>& stored = *job->result();
        // The transaction has committed: its records are written back whatever happened on the
        // page meanwhile (adding tests is off while the job runs), so that they are never stored
        // twice; the page only moves on when it is still the one shown (Back stays possible).
        if (state.savedCalibrationId != calibrationId || state.measuredTests.size() < from + count || stored.size() != count)
            return;
        for (int i = 0; i < count; ++i)
            state.measuredTests[from + i] = stored[i];
        state.storedTestCount = std::max(state.storedTestCount, from + count);
        state.reopenedState = storage::CalibrationState::Verified;
        m_status->setText(tr("Calibration %1 is verified by the circular test after compensation.").arg(calibrationId));
        if (m_wizard.currentPage() != this)
            return;
        m_linked = true;
        m_wizard.next();
    });
    connect(job, &core::JobBase::failed, this, [this, job](const QString& message) {
        finishLink(job);
        showProblem(message);
    });
    connect(job, &core::JobBase::canceled, this, [this, job]() { finishLink(job); });
    m_status->setText(tr("Linking the circular test after compensation to calibration %1…").arg(s.savedCalibrationId));
    job->start();
    emit completeChanged();
}

void VerifyPage::finishLink(core::LinkAfterTestJob* job)
{
    job->deleteLater();
    if (m_linkJob == job)
        m_linkJob = nullptr;
    setAddingTests(true);
    emit completeChanged();
}

void VerifyPage::setAddingTests(bool on)
{
    // While a link job runs, no test may be added to the batch it stores.
    m_useStored->setEnabled(on);
    m_viewer->importAction()->setEnabled(on);
}

void VerifyPage::initializePage()
{
    auto& s = m_wizard.state();
    if (s.reopenedState) {
        // A stored calibration continued: its tests are shown; the test measured with its
        // compensation loaded is imported here or taken from the database, and linked on Next.
        m_useStored->setVisible(m_wizard.database() != nullptr);
        m_status->setText(s.reopenedState == storage::CalibrationState::Verified
                              ? tr("Calibration %1 is verified. Its circular tests are shown; a further test can be added.")
                                    .arg(s.savedCalibrationId)
                              : tr("Calibration %1: import the circular test measured with its compensation loaded (Import trace…) or "
                                   "use a stored trace; Next links it to the calibration.")
                                    .arg(s.savedCalibrationId));
        return;
    }
    // Stored traces are measured ones: a simulated session is verified on the virtual prototype.
    m_useStored->setVisible(m_wizard.database() && !s.source.truth);
    if (s.verification) {
        showResult(*s.verification);
        return;
    }
    if (!s.summary)
        return;
    if (!s.source.truth) {
        // The parameter file is written on the next page: the test after compensation is usually
        // measured later and linked to the stored calibration then.
        m_status->setText(tr("This session was measured on the machine. Import the circular test measured before compensation here "
                             "(Import trace…), if you have it. The parameter file the controller needs is written on the next page: "
                             "save the calibration, load the file, run the circular test again and import its trace; then link it "
                             "on the Calibrations page (Verify with a trace…). Traces you already have can be imported here now."));
        return;
    }
    if (m_job) {
        // Back and Next again while the tests run: the running job is for this very result.
        if (m_jobGeneration == s.resultsGeneration) {
            m_status->setText(tr("Running the circular tests on the virtual prototype…"));
            return;
        }
        retireRunningJob();
    }
    core::VerificationJobParams params;
    params.truth = {s.profile.geometry, *s.source.truth};
    params.compensation = {s.profile.geometry, s.summary->estimate};
    core::VerificationJob* job = core::makeVerificationJob(params, this);
    m_job = job;
    m_jobGeneration = s.resultsGeneration;
    connect(job, &core::JobBase::succeeded, this, [this, job]() {
        m_wizard.state().verification = *job->result();
        showResult(*job->result());
        finish(job);
    });
    connect(job, &core::JobBase::canceled, this, [this, job]() { finish(job); });
    connect(job, &core::JobBase::failed, this, [this, job](const QString& message) {
        m_status->setText(tr("<span style='color:#b00020'>%1</span>").arg(message.toHtmlEscaped()));
        finish(job);
    });
    m_status->setText(tr("Running the circular tests on the virtual prototype…"));
    job->start();
    emit completeChanged();
}

bool VerifyPage::isComplete() const { return !m_job && !m_linkJob; }

void VerifyPage::retireRunningJob()
{
    if (m_linkJob) {
        // Closed while linking: deleting the job cancels it before its transaction; a link
        // already committed stays (the records are reloaded when the wizard closes).
        m_linkJob->disconnect(this);
        m_linkJob->deleteLater();
        m_linkJob = nullptr;
        setAddingTests(true);
    }
    if (m_job) {
        // Deleting a job cancels it and never waits for its worker, which ends on its own.
        m_job->disconnect(this);
        m_job->deleteLater();
        m_job = nullptr;
    }
}

void VerifyPage::finish(core::VerificationJob* job)
{
    job->deleteLater();
    if (m_job == job)
        m_job = nullptr;
    emit completeChanged();
}

void VerifyPage::showResult(const core::VerificationResult& result)
{
    const auto set = m_viewer->setTests({virtualBallbarTest(result.before, tr("Before")), virtualBallbarTest(result.after, tr("After"))});
    m_status->setText(set ? tr("G before %1 µm, after %2 µm; largest tool-tip error after rigid alignment %3 µm → %4 µm.")
                                .arg(formatNumber(result.before.analysis.G_um, 2), formatNumber(result.after.analysis.G_um, 2),
                                     formatNumber(result.before.rigidMaxUm, 2), formatNumber(result.after.rigidMaxUm, 2))
                          : set.error());
}

} // namespace hc::ui
