#include "ui/wizard/SavePage.h"

#include "ui/SolverText.h"
#include "core/StoreCalibrationJob.h"
#include "core/ReportJson.h"
#include "core/TraceImport.h"
#include "solver/CircularAnalysis.h"
#include "storage/CalibrationRepository.h"
#include "storage/ParameterFile.h"
#include "ui/CircularReportViewer.h"
#include "ui/compensation/CompensateDialog.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/wizard/WizardSupport.h"

#include <QAbstractButton>
#include <QCheckBox>
#include <QDateTime>
#include <QDir>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStandardPaths>

#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

SavePage::SavePage(CalibrationWizard& wizard, CircularReportViewer* viewer, QWidget* parent)
    : QWizardPage(parent), m_wizard(wizard), m_viewer(viewer)
{
    setTitle(tr("Save and export"));
    setSubTitle(tr("Store the session and its calibration in the database, write the parameter file and the PDF report."));
    m_store = new QCheckBox(tr("Store session, calibration and circular tests in the &database"), this);
    m_store->setChecked(true);
    m_writeParams = new QCheckBox(tr("Write the &parameter file (hybridcal-params/1):"), this);
    m_writeParams->setChecked(true);
    m_paramsPath = new QLineEdit(this);
    m_paramsPath->setObjectName(u"paramsPath"_s);
    m_writePdf = new QCheckBox(tr("Write the PDF &report:"), this);
    m_writePdf->setChecked(true);
    m_pdfPath = new QLineEdit(this);
    m_pdfPath->setObjectName(u"pdfPath"_s);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setObjectName(u"saveStatus"_s);
    auto* form = new QFormLayout(this);
    form->addRow(m_store);
    form->addRow(m_writeParams, m_paramsPath);
    form->addRow(m_writePdf, m_pdfPath);
    form->addRow(m_status);
    // The identified model at once on a part program (issue 10), stored or not.
    m_compensate = new QPushButton(tr("&Compensate a program…"), this);
    m_compensate->setObjectName(u"wizardCompensate"_s);
    m_compensate->setToolTip(tr("Recompute a part program on the identified model"));
    connect(m_compensate, &QPushButton::clicked, this, [this]() {
        if (!m_wizard.state().summary)
            return;
        auto* dialog = new CompensateDialog(compensationSource(), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->open();
    });
    auto* compensateRow = new QHBoxLayout;
    compensateRow->addWidget(m_compensate);
    compensateRow->addStretch();
    form->addRow(compensateRow);
    setButtonText(QWizard::FinishButton, tr("&Save and finish"));
    // Pressing Finish saves in the background and closes the wizard once all is written; a
    // validatePage() called otherwise (tests) saves without closing.
    connect(&m_wizard, &QWizard::currentIdChanged, this, [this](int) {
        if (QAbstractButton* finish = m_wizard.button(QWizard::FinishButton); finish && !m_finishHooked) {
            m_finishHooked = true;
            connect(finish, &QAbstractButton::pressed, this, [this]() { m_finishPressed = true; });
        }
    });
}

void SavePage::initializePage()
{
    m_saved = false;
    const auto& s = m_wizard.state();
    // Named after the profile and the time, so the previous calibration's files survive;
    // a path the user typed is kept.
    const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (!m_paramsPath->isModified())
        m_paramsPath->setText(QDir(docs).filePath(defaultOutputName(s.profile.name, u"json"_s)));
    if (!m_pdfPath->isModified())
        m_pdfPath->setText(QDir(docs).filePath(defaultOutputName(s.profile.name, u"pdf"_s)));
    m_compensate->setEnabled(s.summary.has_value());
    const bool haveDb = m_wizard.database() != nullptr;
    m_store->setEnabled(haveDb);
    if (!haveDb) {
        m_store->setChecked(false);
        m_store->setToolTip(tr("No database is open: the calibration can only be written to files."));
    }
    if (s.summary)
        m_status->setText(tr("<b>To be saved</b><br>%1%2")
                              .arg(summaryText(s).toHtmlEscaped(),
                                   haveDb ? QString() : tr("<br>No database is open: nothing will be stored in a database.")));
}

CompensationSource SavePage::compensationSource() const
{
    const auto& s = m_wizard.state();
    CompensationSource source;
    source.model.geometry = s.profile.geometry;
    if (s.summary)
        source.model.errors = s.summary->estimate;
    if (s.source.kind == storage::SessionSource::Kind::Simulated)
        source.truth = s.source.truth;
    source.profileName = s.profile.name;
    source.calibrationLabel = s.savedCalibrationId > 0 ? tr("calibration %1").arg(s.savedCalibrationId) : tr("calibration (not stored)");
    return source;
}

bool SavePage::validatePage()
{
    // The background save has ended with everything written: the page may be left.
    if (std::exchange(m_saved, false))
        return true;
    if (m_job)
        return false; // still storing
    auto& s = m_wizard.state();
    if (!s.summary) {
        m_status->setText(tr("Nothing to save: the identification has not finished."));
        return false;
    }
    const bool finishPressed = std::exchange(m_finishPressed, false);
    QStringList done, problems;
    if (m_store->isChecked() && !m_wizard.database())
        problems << tr("no database is open, so the session and calibration were not stored");
    else if (m_store->isChecked() && s.savedCalibrationId == 0) {
        // Stored off the UI thread on the worker's own connection; the files follow.
        startStore(finishPressed);
        return false;
    } else if (m_store->isChecked())
        done << tr("already stored as session %1, calibration %2").arg(s.savedSessionId).arg(s.savedCalibrationId);
    else if (!m_wizard.database())
        done << tr("not stored in a database (none is open)");
    return writeFiles(done, problems);
}

void SavePage::startStore(bool finishWhenDone)
{
    auto& s = m_wizard.state();
    QList<core::CircularTestToStore> tests;
    if (s.verification) {
        tests.append({virtualBallbarTest(s.verification->before, tr("before")), false});
        tests.append({virtualBallbarTest(s.verification->after, tr("after")), true});
    }
    for (int i = 0; i < s.measuredTests.size(); ++i) {
        storage::CircularTestRecord test = s.measuredTests[i];
        if (const auto analysis = solver::analyseTrace(test.trace))
            test.figures = core::circularFigures(*analysis);
        // The first is the test before compensation, the last (of two or more) the one after.
        const bool after = i > 0 && i == s.measuredTests.size() - 1;
        tests.append({std::move(test), after});
    }
    // A stored session is calibrated in place; a new one is stored with its calibration.
    const core::SessionToStore session = s.storedSessionId != 0 ? core::SessionToStore(s.storedSessionId) : core::SessionToStore(s.sessionRecord());
    core::StoreCalibrationJobParams params{m_wizard.databaseLocation(), s.profile.id, session, *s.summary,
                                           core::calibrationReportJson(*s.summary), tests};
    m_job = core::makeStoreCalibrationJob(std::move(params), this);
    core::StoreCalibrationJob* job = m_job;
    const int generation = s.resultsGeneration;
    connect(job, &core::JobBase::succeeded, this, [this, job, generation, finishWhenDone]() {
        job->deleteLater();
        auto& state = m_wizard.state();
        if (state.resultsGeneration != generation)
            return; // the results were discarded meanwhile
        // Only once committed: a rolled-back write is retried on the next press.
        state.savedSessionId = job->result()->sessionId;
        state.savedCalibrationId = job->result()->calibrationId;
        const bool ok = writeFiles({tr("stored as session %1, calibration %2").arg(state.savedSessionId).arg(state.savedCalibrationId)}, {});
        m_saved = ok;
        if (ok && finishWhenDone)
            m_wizard.accept();
    });
    connect(job, &core::JobBase::failed, this, [this, job](const QString& message) {
        job->deleteLater();
        m_status->setText(u"<span style='color:#b00020'>%1</span>"_s.arg(message.toHtmlEscaped()));
    });
    connect(job, &core::JobBase::canceled, job, &QObject::deleteLater);
    m_status->setText(tr("Storing the session, the calibration and the circular tests…"));
    job->start();
}

bool SavePage::writeFiles(QStringList done, QStringList problems)
{
    auto& s = m_wizard.state();
    if (m_writeParams->isChecked()) {
        storage::ParameterFileContent content;
        content.values = s.summary->estimate;
        content.uncertainty = s.summary->sigma;
        content.metadata.insert(u"profile"_s, s.profile.name);
        content.metadata.insert(u"created"_s, QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
        if (auto r = storage::writeParameterFile(m_paramsPath->text(), content); r) {
            done << tr("parameters written to %1").arg(QDir::toNativeSeparators(m_paramsPath->text()));
            // The parameter file is the compensation the controller loads: the stored
            // calibration's compensation is exported (a verified one stays verified).
            if (m_wizard.database() && s.savedCalibrationId != 0)
                if (auto applied = storage::CalibrationRepository(*m_wizard.database())
                                       .apply(s.savedCalibrationId, storage::CalibrationEvent::CompensationExported);
                    !applied)
                    problems << applied.error().toString();
        } else
            problems << r.error().toString();
    }
    if (m_writePdf->isChecked()) {
        // The report is drawn from the viewer's widgets, so it is made on the UI thread.
        m_viewer->setMachineName(s.profile.name);
        m_viewer->setCalibrationSummary(summaryText(s));
        if (m_viewer->testCount() == 0)
            problems << tr("the PDF report needs the circular tests of the Verify page");
        else if (auto r = m_viewer->exportPdf(m_pdfPath->text()); r)
            done << tr("report written to %1").arg(QDir::toNativeSeparators(m_pdfPath->text()));
        else
            problems << r.error();
    }
    if (!problems.isEmpty()) {
        m_status->setText(u"<span style='color:#b00020'>%1</span><br>%2"_s.arg(problems.join(u"; "_s).toHtmlEscaped(), done.join(u"; "_s)));
        return false;
    }
    m_status->setText(done.join(u"; "_s));
    if (s.savedCalibrationId)
        emit saved(s.savedSessionId, s.savedCalibrationId);
    return true;
}

QString SavePage::summaryText(const CalibrationState& s)
{
    const auto& a = s.summary->stage1;
    const auto& b = s.summary->stage2;
    const Eigen::Vector3d centre = s.session ? s.session->centre : s.centre;
    return tr("Session of %1 poses on “%2”, centre (%3, %4, %5) mm, bar %6 mm. Stage 1: rank %7 of %8, residual %9 µm RMS. "
              "Stage 2: rank %10 of %11, residual %12 µm RMS. %13")
        .arg(s.session ? int(s.session->measurements.size()) : 0)
        .arg(s.profile.name)
        .arg(formatNumber(centre.x(), 1), formatNumber(centre.y(), 1), formatNumber(centre.z(), 1), formatNumber(s.sessionBarLengthMm(), 3))
        .arg(a.rank)
        .arg(a.parameters)
        .arg(formatNumber(a.residualRmsUm, 3))
        .arg(b.rank)
        .arg(b.parameters)
        .arg(formatNumber(b.residualRmsUm, 3))
        .arg(summaryMessage(*s.summary));
}

} // namespace hc::ui
