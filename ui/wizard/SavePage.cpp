#include "ui/wizard/SavePage.h"

#include "ui/SolverText.h"
#include "core/StoreCalibrationJob.h"
#include "core/ReportJson.h"
#include "core/TraceImport.h"
#include "solver/CircularAnalysis.h"
#include "storage/AtomicFile.h"
#include "storage/DateText.h"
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
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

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
    auto pathRow = [this](QLineEdit* edit, QPushButton* browse) {
        auto* row = new QHBoxLayout;
        row->addWidget(edit, 1);
        row->addWidget(browse);
        return row;
    };
    auto* browseParams = browseButton(m_paramsPath, tr("Parameter file"), tr("Parameter files (*.json);;All files (*)"));
    browseParams->setObjectName(u"browseParams"_s);
    auto* browsePdf = browseButton(m_pdfPath, tr("PDF report"), tr("PDF files (*.pdf);;All files (*)"));
    browsePdf->setObjectName(u"browsePdf"_s);
    connect(m_writeParams, &QCheckBox::toggled, this, [this, browseParams](bool on) {
        m_paramsPath->setEnabled(on);
        browseParams->setEnabled(on);
    });
    connect(m_writePdf, &QCheckBox::toggled, this, [this, browsePdf](bool on) {
        m_pdfPath->setEnabled(on);
        browsePdf->setEnabled(on);
    });
    auto* form = new QFormLayout(this);
    form->addRow(m_store);
    form->addRow(m_writeParams, pathRow(m_paramsPath, browseParams));
    form->addRow(m_writePdf, pathRow(m_pdfPath, browsePdf));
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
    // a path the user typed or browsed to is kept. The folder is made on save if missing.
    const QString docs = defaultOutputFolder();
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
    if (m_store->isChecked() && !m_wizard.database()) {
        showProblem(tr("no database is open, so the session and calibration cannot be stored"));
        return false;
    }
    QStringList done;
    auto staged = stageFiles(done);
    if (!staged) {
        showProblem(staged.error());
        return false;
    }
    if (m_store->isChecked() && s.savedCalibrationId == 0) {
        // Stored off the UI thread on the worker's own connection; the files go in place as the
        // transaction's last step.
        startStore(std::move(*staged), done, finishPressed);
        return false;
    }
    if (m_store->isChecked())
        done.prepend(tr("already stored as session %1, calibration %2").arg(s.savedSessionId).arg(s.savedCalibrationId));
    else if (!m_wizard.database())
        done.prepend(tr("not stored in a database (none is open)"));
    if (auto placed = (*staged)->commit(); !placed) {
        showProblem(placed.error().toString());
        return false;
    }
    (*staged)->finish();
    // The parameter file written for a calibration stored before: its compensation is exported
    // now (a verified one stays verified).
    if (m_writeParams->isChecked() && m_wizard.database() && s.savedCalibrationId != 0)
        if (auto applied = storage::CalibrationRepository(*m_wizard.database())
                               .apply(s.savedCalibrationId, storage::CalibrationEvent::CompensationExported);
            !applied)
            done << tr("the calibration's state was not stored: %1").arg(applied.error().toString());
    reportSaved(done);
    return true;
}

std::expected<std::shared_ptr<storage::StagedFiles>, QString> SavePage::stageFiles(QStringList& done)
{
    auto& s = m_wizard.state();
    auto files = std::make_shared<storage::StagedFiles>();
    const auto pathOf = [](QLineEdit* edit) { return QDir::cleanPath(QDir::fromNativeSeparators(edit->text().trimmed())); };
    const QString paramsPath = pathOf(m_paramsPath);
    const QString pdfPath = pathOf(m_pdfPath);
    if (m_writeParams->isChecked() && m_writePdf->isChecked() && QFileInfo(paramsPath).absoluteFilePath() == QFileInfo(pdfPath).absoluteFilePath())
        return std::unexpected(tr("the parameter file and the PDF report are the same file"));
    if (m_writeParams->isChecked()) {
        if (m_paramsPath->text().trimmed().isEmpty())
            return std::unexpected(tr("the parameter file has no name"));
        storage::ParameterFileContent content;
        content.values = s.summary->estimate;
        content.uncertainty = s.summary->sigma;
        content.metadata.insert(u"profile"_s, s.profile.name);
        content.metadata.insert(u"created"_s, storage::isoTime(QDateTime::currentDateTimeUtc()));
        if (auto r = files->stage(paramsPath, storage::formatParameters(content)); !r)
            return std::unexpected(r.error().toString());
        done << tr("parameters written to %1").arg(QDir::toNativeSeparators(paramsPath));
    }
    if (m_writePdf->isChecked()) {
        if (m_pdfPath->text().trimmed().isEmpty())
            return std::unexpected(tr("the PDF report has no name"));
        // The report is drawn from the viewer's widgets, so it is made on the UI thread.
        m_viewer->setMachineName(s.profile.name);
        m_viewer->setCalibrationSummary(summaryText(s));
        if (m_viewer->testCount() == 0)
            return std::unexpected(tr("the PDF report needs the circular tests of the Verify page"));
        auto pdf = m_viewer->reportPdf();
        if (!pdf)
            return std::unexpected(pdf.error());
        if (auto r = files->stage(pdfPath, *pdf); !r)
            return std::unexpected(r.error().toString());
        done << tr("report written to %1").arg(QDir::toNativeSeparators(pdfPath));
    }
    return files;
}

void SavePage::startStore(std::shared_ptr<storage::StagedFiles> files, QStringList done, bool finishWhenDone)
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
                                           core::calibrationReportJson(*s.summary), tests, {}};
    // The worker puts the files in place inside the transaction (only file-system calls; the UI
    // thread does not touch them until the job has ended).
    params.beforeCommit = [files]() -> std::expected<void, QString> {
        if (auto placed = files->commit(); !placed)
            return std::unexpected(placed.error().toString());
        return {};
    };
    // The parameter file is the compensation the controller loads: written with the records, the
    // calibration is stored as exported.
    params.compensationExported = m_writeParams->isChecked();
    m_job = core::makeStoreCalibrationJob(std::move(params), this);
    core::StoreCalibrationJob* job = m_job;
    const int generation = s.resultsGeneration;
    connect(job, &core::JobBase::succeeded, this, [this, job, files, done, generation, finishWhenDone]() {
        job->deleteLater();
        files->finish();
        auto& state = m_wizard.state();
        if (state.resultsGeneration != generation)
            return; // the results were discarded meanwhile
        // Only once committed: a rolled-back write is retried on the next press.
        state.savedSessionId = job->result()->sessionId;
        state.savedCalibrationId = job->result()->calibrationId;
        QStringList all = done;
        all.prepend(tr("stored as session %1, calibration %2").arg(state.savedSessionId).arg(state.savedCalibrationId));
        reportSaved(all);
        m_saved = true;
        if (finishWhenDone)
            m_wizard.accept();
    });
    connect(job, &core::JobBase::failed, this, [this, job, files](const QString& message) {
        job->deleteLater();
        files->rollback(); // a commit that failed after the files went in place
        showProblem(message);
    });
    connect(job, &core::JobBase::canceled, this, [job, files]() {
        job->deleteLater();
        files->rollback();
    });
    m_status->setText(tr("Storing the session, the calibration and the circular tests…"));
    job->start();
}

void SavePage::showProblem(const QString& problem)
{
    m_status->setText(u"<span style='color:#b00020'>%1</span>"_s.arg(tr("Nothing was saved: %1").arg(problem).toHtmlEscaped()));
}

void SavePage::reportSaved(const QStringList& done)
{
    m_status->setText(done.join(u"; "_s).toHtmlEscaped());
    const auto& s = m_wizard.state();
    if (s.savedCalibrationId)
        emit saved(s.savedSessionId, s.savedCalibrationId);
}

QPushButton* SavePage::browseButton(QLineEdit* edit, const QString& caption, const QString& filter)
{
    auto* button = new QPushButton(tr("Browse…"), this);
    button->setToolTip(tr("Choose where to write the file"));
    connect(button, &QPushButton::clicked, this, [this, edit, caption, filter]() {
        const QString path = QFileDialog::getSaveFileName(this, caption, edit->text(), filter);
        if (path.isEmpty())
            return;
        edit->setText(QDir::toNativeSeparators(path));
        edit->setModified(true); // kept when the page is shown again
    });
    return button;
}

QString SavePage::summaryText(const CalibrationState& s)
{
    const auto& a = s.summary->stage1;
    const auto& b = s.summary->stage2;
    const Eigen::Vector3d centre = s.session ? s.session->centre : s.centre;
    // The findings beyond the stages' ranks and residuals, which the sentence already gives
    // (summaryMessage would repeat them: the summary was printed twice).
    QStringList findings;
    for (const auto& f : s.summary->findings)
        if (f.kind != solver::Finding::Kind::Summary)
            findings << findingText(f, *s.summary);
    // Everything the operator entered on the set-up page.
    const QString entered = tr("Operator: %1; air temperature: %2.")
                                .arg(s.operatorName.isEmpty() ? tr("not recorded") : s.operatorName,
                                     s.temperatureC ? tr("%1 °C").arg(formatNumber(*s.temperatureC, 1)) : tr("not recorded"));
    return entered + u' ' + tr("Session of %1 poses on “%2”, centre (%3, %4, %5) mm, bar %6 mm. Stage 1: rank %7 of %8, residual %9 µm RMS. "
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
        .arg(findings.isEmpty() ? QString() : findings.join(u"; "_s) + u'.');
}

} // namespace hc::ui
