#include "ui/records/CircularTestsPage.h"

#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/SessionRepository.h"
#include "storage/Database.h"
#include "ui/CircularReportViewer.h"
#include "ui/RecordBrowser.h"
#include "ui/VerdictModel.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/records/RecordFormat.h"

#include <QAction>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QMessageBox>
#include <QSet>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

CircularTestsPage::CircularTestsPage(QWidget* parent) : QWidget(parent)
{
    using T = storage::CircularTestRecord;
    const Qt::Alignment left = Qt::AlignLeft | Qt::AlignVCenter;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    const QString none = tr("—");
    m_model = new CircularTestTableModel(
        {
            {tr("Id"), [](const T& t) { return QString::number(t.id); }, [](const T& t) { return t.id; }, right},
            {tr("Machine"), [this](const T& t) { return m_machineName ? m_machineName(t.profileId) : QString(); }, {}, left},
            {tr("Label"), [](const T& t) { return t.label; }, {}, left},
            {tr("Verdict"),
             [this](const T& t) {
                 const auto profile = m_profiles ? m_profiles(t.profileId) : std::nullopt;
                 const QString text = profile ? listVerdict(t, *profile) : QString();
                 return text.isEmpty() ? tr("no limit") : text;
             },
             {}, left},
            {tr("Created"), [](const T& t) { return formatWhen(t.created); }, [](const T& t) { return t.created; }, left},
            {tr("Mode"), [](const T& t) { return t.mode; }, {}, left},
            {tr("Radius"), [](const T& t) { return formatMillimetres(t.trace.radius); }, [](const T& t) { return t.trace.radius; }, right},
            {tr("G"), [](const T& t) { return formatMicrometres(t.figures.G_um); }, [](const T& t) { return t.figures.G_um; }, right},
            {tr("G(b)"), [](const T& t) { return formatMicrometres(t.figures.G_bidirectional_um); }, [](const T& t) { return t.figures.G_bidirectional_um; },
             right},
            {tr("Calibration"), [none](const T& t) { return t.calibrationId ? QString::number(*t.calibrationId) : none; },
             [](const T& t) { return t.calibrationId.value_or(0); }, right},
        },
        this);
    m_viewer = new CircularReportViewer;
    m_browser = new RecordBrowser(m_model, m_viewer, this);
    m_browser->enableMachineAndDateFilters(1, 3);
    m_browser->setCountCaption(tr("Circular tests"));
    m_browser->setEmptyText(tr("<p><b>No circular test yet.</b></p><p>Import a ball-bar trace (File → Import circular-test trace…) "
                               "to see its ISO 230-4 figures, or verify a calibration in the guided calibration.</p>"));
    m_browser->setPaneSizes(300, 1100); // the report viewer needs the room (its tables beside the plot at 1024 px)
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_browser);

    connect(m_browser->table()->selectionModel(), &QItemSelectionModel::selectionChanged, this, &CircularTestsPage::openSelected);

    m_link = new QAction(tr("&Link to calibration…"), this);
    m_link->setObjectName(u"linkToCalibrationAction"_s);
    m_link->setToolTip(tr("The selected test was measured with a calibration's compensation loaded: link it, and the calibration is verified"));
    m_link->setEnabled(false);
    connect(m_link, &QAction::triggered, this, &CircularTestsPage::linkSelected);
    m_browser->table()->addAction(m_link);
    m_browser->table()->setContextMenuPolicy(Qt::ActionsContextMenu);
    connect(m_browser, &RecordBrowser::currentRowChanged, this,
            [this](int row) { m_link->setEnabled(m_db && row >= 0 && row < m_model->rowCount() && !m_model->record(row).calibrationId); });
    m_askCalibration = [this](const QList<storage::CalibrationRecord>& candidates) -> std::optional<qint64> {
        QStringList items;
        for (const auto& c : candidates)
            items << tr("Calibration %1 of session %2 (%3), %4")
                         .arg(c.id)
                         .arg(c.sessionId)
                         .arg(formatWhen(c.created), CalibrationsPage::stateText(c.state));
        bool ok = false;
        const QString chosen = QInputDialog::getItem(this, tr("Link to calibration"),
                                                     tr("The calibration whose compensation was loaded when this test was measured:"),
                                                     items, 0, false, &ok);
        const auto index = items.indexOf(chosen);
        return ok && index >= 0 ? std::optional(candidates[index].id) : std::nullopt;
    };
    connect(m_viewer, &CircularReportViewer::statusMessage, this, &CircularTestsPage::statusMessage);
    // A trace imported from the viewer's toolbar is stored like one from the File menu, by one
    // job that also hands the stored test to the viewer.
    m_viewer->setImporter([this](const QString& path) {
        bool handled = false;
        emit importRequested(path, &handled);
        return handled;
    });
}

void CircularTestsPage::setMachineProfiles(std::function<std::optional<storage::MachineProfile>(qint64)> profiles)
{
    m_profiles = std::move(profiles);
    m_viewer->setProfileLookup(m_profiles);
}

QString CircularTestsPage::listVerdict(const storage::CircularTestRecord& test, const storage::MachineProfile& profile)
{
    if (profile.tolerances.empty())
        return {};
    model::Tolerances iso;
    iso.G_um = profile.tolerances.G_um;
    iso.G_bidirectional_um = profile.tolerances.G_bidirectional_um;
    iso.H_um = profile.tolerances.H_um;
    const bool axisLimits = !(iso == profile.tolerances);
    if (iso.empty())
        return tr("axes: open the test");
    solver::CircularAnalysis figures;
    figures.G_um = test.figures.G_um;
    figures.G_bidirectional_um = test.figures.G_bidirectional_um;
    figures.hysteresis_um = test.figures.hysteresis_um;
    figures.directions.resize(2); // the stored hysteresis is that of both directions
    const solver::TestVerdict v = solver::judge(iso, figures, nullptr);
    const QString text = testVerdictText(v);
    return axisLimits ? tr("%1; axes: open the test").arg(text) : text;
}

std::expected<void, QString> CircularTestsPage::reload()
{
    if (!m_db)
        return {};
    auto tests = storage::CircularTestRepository(*m_db).list();
    if (!tests)
        return std::unexpected(tests.error().toString());
    m_model->setRecords(*tests);
    return {};
}

std::expected<QList<storage::CalibrationRecord>, QString> CircularTestsPage::linkCandidates(int row) const
{
    if (!m_db || row < 0 || row >= m_model->rowCount())
        return std::unexpected(tr("no circular test is selected"));
    const auto sessions = storage::SessionRepository(*m_db).list(m_model->record(row).profileId);
    if (!sessions)
        return std::unexpected(sessions.error().toString());
    QSet<qint64> ofMachine;
    for (const auto& s : *sessions)
        ofMachine.insert(s.id);
    const auto calibrations = storage::CalibrationRepository(*m_db).list();
    if (!calibrations)
        return std::unexpected(calibrations.error().toString());
    QList<storage::CalibrationRecord> out;
    for (const auto& c : *calibrations)
        if (ofMachine.contains(c.sessionId) && c.state != storage::CalibrationState::Rejected)
            out << c;
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id > b.id; });
    return out;
}

std::expected<void, QString> CircularTestsPage::linkToCalibration(int row, qint64 calibrationId)
{
    if (!m_db || row < 0 || row >= m_model->rowCount())
        return std::unexpected(tr("no circular test is selected"));
    const qint64 testId = m_model->record(row).id;
    if (auto linked = storage::CircularTestRepository(*m_db).linkToCalibration(testId, calibrationId); !linked)
        return std::unexpected(linked.error().toString());
    if (auto reloaded = reload(); !reloaded)
        return reloaded;
    for (int r = 0; r < m_model->rowCount(); ++r)
        if (m_model->record(r).id == testId)
            m_browser->selectSourceRow(r);
    emit testLinked(calibrationId);
    emit statusMessage(tr("Circular test %1 verifies calibration %2.").arg(testId).arg(calibrationId));
    return {};
}

void CircularTestsPage::linkSelected()
{
    const int row = m_browser->currentSourceRow();
    if (row < 0 || !m_askCalibration)
        return;
    const auto candidates = linkCandidates(row);
    if (!candidates || candidates->isEmpty()) {
        QMessageBox::information(this, tr("Link to calibration"),
                                 candidates ? tr("This machine has no calibration that can be verified (none stored, or all rejected).")
                                            : candidates.error());
        return;
    }
    const auto chosen = m_askCalibration(*candidates);
    if (!chosen)
        return;
    if (auto done = linkToCalibration(row, *chosen); !done)
        QMessageBox::warning(this, tr("Link to calibration"), tr("The test was not linked: %1").arg(done.error()));
}

void CircularTestsPage::openSelected()
{
    QList<qint64> ids;
    for (int row : m_browser->selectedSourceRows())
        ids << m_model->record(row).id;
    if (!ids.isEmpty())
        openTests(ids.mid(0, kMaxShown));
}

void CircularTestsPage::openTests(const QList<qint64>& ids)
{
    if (!m_db) {
        emit statusMessage(tr("No database is open."));
        return;
    }
    // The samples are read on a worker's own connection; a newer selection replaces an older one.
    delete m_loading;
    m_loading = core::makeLoadTestsJob({m_location, ids}, this);
    core::LoadTestsJob* job = m_loading;
    connect(job, &core::JobBase::succeeded, this, [this, job]() { show(*job->result()); });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) { emit statusMessage(message); });
    job->start();
}

void CircularTestsPage::show(const core::LoadedTests& loaded)
{
    // The report names the machine and, for a test that verifies a calibration, summarises it.
    QString machine, summary;
    for (qsizetype i = 0; i < loaded.tests.size(); ++i) {
        if (m_machineName)
            if (const QString name = m_machineName(loaded.tests[i].profileId); !name.isEmpty())
                machine = name;
        if (loaded.calibrations[i])
            summary = CalibrationsPage::summary(*loaded.calibrations[i]);
    }
    m_viewer->setMachineName(machine);
    m_viewer->setCalibrationSummary(summary);
    if (auto shown = m_viewer->setTests(loaded.tests); !shown)
        emit statusMessage(shown.error());
    else
        emit testsOpened(int(loaded.tests.size()));
}

} // namespace hc::ui
