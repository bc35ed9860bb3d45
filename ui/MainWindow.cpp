#include "ui/MainWindow.h"

#include "core/TraceImport.h"

#include "solver/CircularAnalysis.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "ui/wizard/CalibrationWizard.h"
#include "ui/CircularReportViewer.h"
#include "ui/Icons.h"
#include "ui/ProfileEditor.h"
#include "ui/RecordBrowser.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QToolBar>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {
QString trMain(const char* text) { return QCoreApplication::translate("hc::ui::MainWindow", text); }
QString mm(double v, int decimals = 1) { return trMain("%1 mm").arg(QLocale().toString(v, 'f', decimals)); }
QString um(double v) { return trMain("%1 µm").arg(QLocale().toString(v, 'f', 2)); }
QString when(const QDateTime& t) { return t.isValid() ? QLocale().toString(t.toLocalTime(), QLocale::ShortFormat) : QString(); }
} // namespace

ProfileTableModel* makeProfileTableModel(QObject* parent)
{
    using M = storage::MachineProfile;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    return new ProfileTableModel(
        {
            {trMain("Name"), [](const M& p) { return p.name; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("r_a"), [](const M& p) { return mm(p.geometry.ra); }, [](const M& p) { return p.geometry.ra; }, right},
            {trMain("r_b"), [](const M& p) { return mm(p.geometry.rb); }, [](const M& p) { return p.geometry.rb; }, right},
            {trMain("Stroke"), [](const M& p) { return mm(p.geometry.stroke); }, [](const M& p) { return p.geometry.stroke; }, right},
            {trMain("Ball-bar"), [](const M& p) { return p.ballbar.model; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Updated"), [](const M& p) { return when(p.updated); }, [](const M& p) { return p.updated; }, Qt::AlignLeft | Qt::AlignVCenter},
        },
        parent);
}

SessionTableModel* makeSessionTableModel(QObject* parent)
{
    using S = storage::SessionSummary;
    return new SessionTableModel(
        {
            {trMain("Id"), [](const S& s) { return QString::number(s.id); }, [](const S& s) { return s.id; }, Qt::AlignRight | Qt::AlignVCenter},
            {trMain("Profile"), [](const S& s) { return s.profileName; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Created"), [](const S& s) { return when(s.created); }, [](const S& s) { return s.created; }, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Operator"), [](const S& s) { return s.operatorName; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Source"), [](const S& s) { return s.source; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Poses"), [](const S& s) { return QString::number(s.measurements); }, [](const S& s) { return s.measurements; },
             Qt::AlignRight | Qt::AlignVCenter},
            {trMain("Calibrated"), [](const S& s) { return s.latestCalibrationAt ? when(*s.latestCalibrationAt) : trMain("no"); },
             [](const S& s) { return s.latestCalibrationAt.value_or(QDateTime()); }, Qt::AlignLeft | Qt::AlignVCenter},
        },
        parent);
}

CalibrationTableModel* makeCalibrationTableModel(QObject* parent)
{
    using C = storage::CalibrationRecord;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    return new CalibrationTableModel(
        {
            {trMain("Id"), [](const C& c) { return QString::number(c.id); }, [](const C& c) { return c.id; }, right},
            {trMain("Session"), [](const C& c) { return QString::number(c.sessionId); }, [](const C& c) { return c.sessionId; }, right},
            {trMain("Created"), [](const C& c) { return when(c.created); }, [](const C& c) { return c.created; }, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Rank 1 / 2"), [](const C& c) { return u"%1 / %2"_s.arg(c.stage1Rank).arg(c.stage2Rank); }, [](const C& c) { return c.stage1Rank; }, right},
            {trMain("Residual 1"), [](const C& c) { return um(c.stage1ResidualRmsUm); }, [](const C& c) { return c.stage1ResidualRmsUm; }, right},
            {trMain("Residual 2"), [](const C& c) { return um(c.stage2ResidualRmsUm); }, [](const C& c) { return c.stage2ResidualRmsUm; }, right},
            {trMain("Version"), [](const C& c) { return c.softwareVersion; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
        },
        parent);
}

CircularTestTableModel* makeCircularTestTableModel(QObject* parent)
{
    using T = storage::CircularTestRecord;
    const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
    return new CircularTestTableModel(
        {
            {trMain("Id"), [](const T& t) { return QString::number(t.id); }, [](const T& t) { return t.id; }, right},
            {trMain("Label"), [](const T& t) { return t.label; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Created"), [](const T& t) { return when(t.created); }, [](const T& t) { return t.created; }, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Mode"), [](const T& t) { return t.mode; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            {trMain("Radius"), [](const T& t) { return mm(t.trace.radius); }, [](const T& t) { return t.trace.radius; }, right},
            {trMain("G"), [](const T& t) { return um(t.figures.G_um); }, [](const T& t) { return t.figures.G_um; }, right},
            {trMain("G(b)"), [](const T& t) { return um(t.figures.G_bidirectional_um); }, [](const T& t) { return t.figures.G_bidirectional_um; }, right},
            {trMain("Calibration"), [](const T& t) { return t.calibrationId ? QString::number(*t.calibrationId) : trMain("—"); },
             [](const T& t) { return t.calibrationId.value_or(0); }, right},
        },
        parent);
}

MainWindow::MainWindow(const QString& databaseLocation, QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("HybridCal — calibration workstation"));
    setObjectName(u"MainWindow"_s);
    setWindowIcon(workstationIcon(IconKind::Application));
    m_confirm = [this](const QString& question) {
        return QMessageBox::question(this, tr("HybridCal"), question, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
    };

    m_profiles = makeProfileTableModel(this);
    m_sessions = makeSessionTableModel(this);
    m_calibrations = makeCalibrationTableModel(this);
    m_tests = makeCircularTestTableModel(this);

    m_profileEditor = new ProfileEditor;
    m_profileBrowser = new RecordBrowser(m_profiles, m_profileEditor);
    m_sessionDetail = new QTextBrowser;
    m_sessionBrowser = new RecordBrowser(m_sessions, m_sessionDetail);
    m_calibrationDetail = new QTextBrowser;
    m_calibrationBrowser = new RecordBrowser(m_calibrations, m_calibrationDetail);
    m_viewer = new CircularReportViewer;
    m_testBrowser = new RecordBrowser(m_tests, m_viewer);
    m_testBrowser->setPaneSizes(380, 1100); // the report viewer needs the room

    m_navigation = new QListWidget;
    m_navigation->setObjectName(u"navigation"_s);
    m_navigation->addItems({tr("Machine profiles"), tr("Sessions"), tr("Calibrations"), tr("Circular tests")});
    m_navigation->setMaximumWidth(200);
    m_navigation->setMinimumWidth(150);
    m_navigation->setIconSize(QSize(22, 22));
    const char* icons[] = {"preferences-system", "view-list-details", "applications-science", "view-statistics"};
    for (int i = 0; i < 4; ++i)
        m_navigation->item(i)->setIcon(QIcon::fromTheme(QString::fromLatin1(icons[i])));
    m_pages = new QStackedWidget;
    m_pages->addWidget(m_profileBrowser);
    m_pages->addWidget(m_sessionBrowser);
    m_pages->addWidget(m_calibrationBrowser);
    m_pages->addWidget(m_testBrowser);
    connect(m_navigation, &QListWidget::currentRowChanged, m_pages, &QStackedWidget::setCurrentIndex);

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(m_navigation);
    splitter->addWidget(m_pages);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({170, 1100});
    setCentralWidget(splitter);

    m_databaseLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_databaseLabel);
    createActions();

    connect(m_profileBrowser, &RecordBrowser::currentRowChanged, this, [this](int row) {
        if (row < 0 || row >= m_profiles->rowCount())
            return;
        const storage::MachineProfile& chosen = m_profiles->record(row);
        if (m_profileEditor->isModified()) {
            // The same profile again (a reload): keep the edits as they are.
            if (chosen.id != 0 && chosen.id == m_profileEditor->profile().id)
                return;
            if (!discardProfileEdits()) {
                selectProfile(m_profileEditor->profile().id);
                return;
            }
        }
        m_profileEditor->setProfile(chosen);
    });
    connect(m_profileEditor, &ProfileEditor::saveRequested, this, [this](const storage::MachineProfile& p) {
        if (auto r = saveProfile(p); !r)
            warn(r.error());
    });
    connect(m_profileEditor, &ProfileEditor::duplicateRequested, this, [this](const storage::MachineProfile& p) {
        if (auto r = duplicateProfile(p.id); !r)
            warn(r.error());
    });
    connect(m_profileEditor, &ProfileEditor::deleteRequested, this, [this](const storage::MachineProfile& p) {
        if (!m_confirm(tr("Delete the machine profile “%1”? This cannot be undone.").arg(p.name)))
            return;
        if (auto r = deleteProfile(p.id); !r)
            warn(r.error());
    });
    connect(m_profileEditor, &ProfileEditor::newRequested, this, [this]() {
        if (!discardProfileEdits())
            return;
        storage::MachineProfile fresh;
        fresh.name = tr("New machine");
        m_profileBrowser->table()->clearSelection();
        m_profileEditor->setProfile(fresh);
        m_profileEditor->nameEdit()->setFocus();
        m_profileEditor->nameEdit()->selectAll();
    });
    connect(m_sessionBrowser, &RecordBrowser::currentRowChanged, this, &MainWindow::showSessionDetail);
    connect(m_calibrationBrowser, &RecordBrowser::currentRowChanged, this, &MainWindow::showCalibrationDetail);
    connect(m_testBrowser->table()->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this]() {
        QList<qint64> ids;
        for (int row : m_testBrowser->selectedSourceRows())
            ids << m_tests->record(row).id;
        if (!ids.isEmpty())
            if (auto r = openTests(ids.mid(0, 4)); !r)
                showMessage(r.error());
    });
    connect(m_viewer, &CircularReportViewer::statusMessage, this, &MainWindow::showMessage);
    // A trace imported from the viewer's toolbar is stored like one from the File menu; the
    // viewer shows the stored test once the import job has finished.
    connect(m_viewer, &CircularReportViewer::traceImported, this, [this](const storage::CircularTestRecord& record) {
        const qint64 profile = currentProfileId();
        Q_UNUSED(record);
        if (profile == 0) {
            showMessage(tr("Trace shown but not stored: select a machine profile to store imported traces"));
            return;
        }
        startImport(core::ImportJobParams::Kind::Trace, m_viewer->lastImportedPath(), profile);
    });

    QSettings settings;
    restoreGeometry(settings.value(u"mainWindow/geometry"_s).toByteArray());
    restoreState(settings.value(u"mainWindow/state"_s).toByteArray());
    if (!restoreGeometry(settings.value(u"mainWindow/geometry"_s).toByteArray()))
        resize(1280, 820);
    m_navigation->setCurrentRow(settings.value(u"mainWindow/page"_s, 0).toInt());

    const QString location = databaseLocation.isEmpty() ? storage::Database::defaultLocation() : databaseLocation;
    if (auto opened = openDatabase(location); !opened)
        showMessage(opened.error());
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newDb = file->addAction(QIcon::fromTheme(u"document-new"_s), tr("&New database…"), this, &MainWindow::newDatabaseInteractively);
    newDb->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    QAction* openDb = file->addAction(workstationIcon(IconKind::OpenDatabase), tr("&Open database…"), this, &MainWindow::openDatabaseInteractively);
    openDb->setShortcut(QKeySequence::Open);
    file->addAction(QIcon::fromTheme(u"network-server"_s), tr("Connect to &PostgreSQL…"), this, &MainWindow::connectPostgresInteractively);
    file->addSeparator();
    QAction* importSession = file->addAction(workstationIcon(IconKind::ImportSession), tr("&Import session…"), this,
                                             &MainWindow::importSessionInteractively);
    importSession->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    QAction* importTrace = file->addAction(workstationIcon(IconKind::ImportTrace), tr("Import circular-test &trace…"), this, &MainWindow::importTraceInteractively);
    importTrace->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));
    file->addAction(m_viewer->exportPdfAction());
    file->addSeparator();
    QAction* quit = file->addAction(QIcon::fromTheme(u"application-exit"_s), tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* calibration = menuBar()->addMenu(tr("&Calibration"));
    m_calibrate = calibration->addAction(workstationIcon(IconKind::Calibrate), tr("&Guided calibration…"), this, &MainWindow::startCalibration);
    m_calibrate->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    m_calibrate->setStatusTip(tr("Set up, plan, measure, identify, verify and save a calibration step by step"));
    QAction* refresh = calibration->addAction(workstationIcon(IconKind::Reload), tr("&Reload"), this, &MainWindow::reload);
    refresh->setShortcut(QKeySequence::Refresh);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    const QString names[] = {tr("Machine &profiles"), tr("&Sessions"), tr("&Calibrations"), tr("Circular &tests")};
    for (int i = 0; i < 4; ++i) {
        QAction* a = view->addAction(names[i], this, [this, i]() { showPage(Page(i)); });
        a->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + i)));
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About HybridCal"), this, [this]() {
        QMessageBox::about(this, tr("About HybridCal"),
                           tr("<b>HybridCal %1</b><br>Ball-bar calibration of a 5-axis hybrid machine tool "
                              "(3-DOF parallel arm, 2-DOF wrist), verified by ISO 230-4 circular tests.")
                               .arg(QStringLiteral(HYBRIDCAL_VERSION)));
    });

    QToolBar* toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName(u"mainToolBar"_s);
    toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolbar->addAction(openDb);
    toolbar->addAction(importSession);
    toolbar->addAction(m_calibrate);
    toolbar->addAction(refresh);
    toolbar->setIconSize(QSize(22, 22));
}

std::expected<void, QString> MainWindow::openDatabase(const QString& location)
{
    if (m_import && m_import->isRunning())
        return std::unexpected(tr("An import into %1 is still running; open another database when it has finished.")
                                   .arg(m_db ? m_db->location() : QString()));
    auto db = storage::Database::open(location);
    if (!db)
        return std::unexpected(tr("Cannot open the database %1: %2").arg(storage::Database::displayLocation(location), db.error().toString()));
    m_db.reset();
    m_db.emplace(std::move(*db));
    m_connectionLocation = location; // with its password: worker threads open their own connections
    const QString shown = storage::Database::isPostgresUrl(location) ? m_db->location() : QDir::toNativeSeparators(location);
    m_databaseLabel->setText(tr("Database: %1").arg(shown));
    reload();
    showMessage(tr("Opened %1").arg(shown));
    emit databaseChanged(location);
    return {};
}

void MainWindow::reload()
{
    if (!m_db)
        return;
    QStringList problems;
    if (auto profiles = storage::ProfileRepository(*m_db).list())
        m_profiles->setRecords(*profiles);
    else
        problems << profiles.error().toString();
    if (auto sessions = storage::SessionRepository(*m_db).list())
        m_sessions->setRecords(*sessions);
    else
        problems << sessions.error().toString();
    if (auto calibrations = storage::CalibrationRepository(*m_db).list())
        m_calibrations->setRecords(*calibrations);
    else
        problems << calibrations.error().toString();
    if (auto tests = storage::CircularTestRepository(*m_db).list())
        m_tests->setRecords(*tests);
    else
        problems << tests.error().toString();
    if (m_profiles->rowCount() > 0 && m_profileBrowser->currentSourceRow() < 0)
        m_profileBrowser->selectSourceRow(0);
    if (!problems.isEmpty())
        showMessage(problems.join(u"; "_s));
}

void MainWindow::showPage(Page page) { m_navigation->setCurrentRow(int(page)); }
MainWindow::Page MainWindow::currentPage() const { return Page(m_pages->currentIndex()); }

RecordBrowser* MainWindow::browser(Page page) const
{
    switch (page) {
    case Page::Profiles: return m_profileBrowser;
    case Page::Sessions: return m_sessionBrowser;
    case Page::Calibrations: return m_calibrationBrowser;
    case Page::CircularTests: return m_testBrowser;
    }
    return nullptr;
}

void MainWindow::showMessage(const QString& text) { statusBar()->showMessage(text, 8000); }

void MainWindow::warn(const QString& text)
{
    showMessage(text);
    QMessageBox::warning(this, tr("HybridCal"), text);
}

qint64 MainWindow::currentProfileId() const
{
    const int row = m_profileBrowser->currentSourceRow();
    if (row >= 0)
        return m_profiles->record(row).id;
    return m_profiles->rowCount() > 0 ? m_profiles->record(0).id : 0;
}

std::expected<qint64, QString> MainWindow::saveProfile(const storage::MachineProfile& profile)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    const auto errors = validateProfile(profile);
    if (!errors.isEmpty())
        return std::unexpected(tr("The profile was not saved: %1").arg(errors.first()));
    storage::ProfileRepository repo(*m_db);
    qint64 id = profile.id;
    if (id == 0) {
        auto added = repo.add(profile);
        if (!added)
            return std::unexpected(added.error().toString());
        id = *added;
    } else if (auto updated = repo.update(profile); !updated) {
        return std::unexpected(updated.error().toString());
    }
    // Stored: the editor holds nothing unsaved any more.
    m_profileEditor->setModified(false);
    reload();
    for (int r = 0; r < m_profiles->rowCount(); ++r)
        if (m_profiles->record(r).id == id)
            m_profileBrowser->selectSourceRow(r);
    showMessage(tr("Saved profile “%1”").arg(profile.name));
    return id;
}

std::expected<qint64, QString> MainWindow::duplicateProfile(qint64 id)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    storage::ProfileRepository repo(*m_db);
    auto original = repo.get(id);
    if (!original)
        return std::unexpected(original.error().toString());
    QString name = tr("%1 (copy)").arg(original->name);
    for (int n = 2; repo.findByName(name).has_value(); ++n)
        name = tr("%1 (copy %2)").arg(original->name).arg(n);
    auto copy = repo.duplicate(id, name);
    if (!copy)
        return std::unexpected(copy.error().toString());
    reload();
    for (int r = 0; r < m_profiles->rowCount(); ++r)
        if (m_profiles->record(r).id == *copy)
            m_profileBrowser->selectSourceRow(r);
    showMessage(tr("Duplicated as “%1”").arg(name));
    return *copy;
}

std::expected<void, QString> MainWindow::deleteProfile(qint64 id)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    storage::ProfileRepository repo(*m_db);
    auto removed = repo.remove(id);
    if (!removed && removed.error().code == storage::StorageError::Code::InUse) {
        if (!m_confirm(tr("%1\nDelete the profile together with its sessions, calibrations and circular tests?").arg(removed.error().message)))
            return std::unexpected(tr("Kept the profile: %1").arg(removed.error().message));
        removed = repo.remove(id, storage::ProfileRepository::Removal::Cascade);
    }
    if (!removed)
        return std::unexpected(removed.error().toString());
    reload();
    showMessage(tr("Profile deleted"));
    return {};
}

std::expected<void, QString> MainWindow::openTests(const QList<qint64>& ids)
{
    if (!m_db)
        return std::unexpected(tr("No database is open."));
    QList<storage::CircularTestRecord> tests;
    storage::CircularTestRepository repo(*m_db);
    for (qint64 id : ids) {
        auto t = repo.get(id);
        if (!t)
            return std::unexpected(t.error().toString());
        tests << *t;
    }
    // The report names the machine and, for a test that verifies a calibration, summarises it.
    QString machine, summary;
    for (const auto& t : tests) {
        for (const auto& p : m_profiles->records())
            if (p.id == t.profileId)
                machine = p.name;
        if (t.calibrationId)
            if (auto c = storage::CalibrationRepository(*m_db).get(*t.calibrationId))
                summary = tr("Calibration %1 of session %2 (%3): stage 1 rank %4 of 26, residual %5 RMS; stage 2 rank %6 of 21, "
                             "residual %7 RMS.")
                              .arg(c->id)
                              .arg(c->sessionId)
                              .arg(when(c->created))
                              .arg(c->stage1Rank)
                              .arg(um(c->stage1ResidualRmsUm))
                              .arg(c->stage2Rank)
                              .arg(um(c->stage2ResidualRmsUm));
    }
    m_viewer->setMachineName(machine);
    m_viewer->setCalibrationSummary(summary);
    return m_viewer->setTests(tests);
}

void MainWindow::showSessionDetail(int row)
{
    if (row < 0 || row >= m_sessions->rowCount() || !m_db) {
        m_sessionDetail->clear();
        return;
    }
    auto session = storage::SessionRepository(*m_db).get(m_sessions->record(row).id);
    if (!session) {
        m_sessionDetail->setPlainText(session.error().toString());
        return;
    }
    QString html = tr("<h3>Session %1 — %2</h3>").arg(session->id).arg(session->profileName.toHtmlEscaped());
    html += tr("<p>Ball-bar centre (%1, %2, %3) mm, bar %4, operator %5, %6 poses.</p>")
                .arg(session->centre.x())
                .arg(session->centre.y())
                .arg(session->centre.z())
                .arg(session->barLengthMm > 0 ? mm(session->barLengthMm, 3) : tr("not recorded"))
                .arg(session->operatorName.isEmpty() ? tr("not recorded") : session->operatorName.toHtmlEscaped())
                .arg(session->rows.size());
    html += u"<table border=0 cellspacing=0 cellpadding=3><tr><th>#</th><th>θ1 (°)</th><th>θ2 (°)</th><th>t3 (mm)</th><th>θ4 (°)</th>"
            "<th>θ5 (°)</th><th>length (mm)</th><th></th></tr>"_s;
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
    m_sessionDetail->setHtml(html);
}

void MainWindow::showCalibrationDetail(int row)
{
    if (row < 0 || row >= m_calibrations->rowCount()) {
        m_calibrationDetail->clear();
        return;
    }
    const auto& c = m_calibrations->record(row);
    QString html = tr("<h3>Calibration %1 of session %2</h3><p>Stage 1 rank %3 of 26, residual %4 RMS; stage 2 rank %5 of 21, "
                      "residual %6 RMS. HybridCal %7.</p>")
                       .arg(c.id)
                       .arg(c.sessionId)
                       .arg(c.stage1Rank)
                       .arg(um(c.stage1ResidualRmsUm))
                       .arg(c.stage2Rank)
                       .arg(um(c.stage2ResidualRmsUm))
                       .arg(c.softwareVersion.toHtmlEscaped());
    html += tr("<table cellspacing=0 cellpadding=3><tr><th align=left>Parameter</th><th align=right>Estimate</th><th align=right>1σ</th><th align=left>Meaning</th></tr>");
    const auto catalogue = model::parameterCatalogue();
    for (int i = 0; i < int(catalogue.size()); ++i) {
        const auto& info = catalogue[i];
        const QString unit = QString::fromUtf8(model::unitSymbol(info.unit).data(), qsizetype(model::unitSymbol(info.unit).size()));
        html += u"<tr><td>%1</td><td align=right>%2 %4</td><td align=right>± %3 %4</td><td>%5</td></tr>"_s
                    .arg(QString::fromLatin1(info.name.data(), qsizetype(info.name.size())))
                    .arg(c.estimate.at(i), 0, 'f', 2)
                    .arg(c.sigma.at(i), 0, 'f', 2)
                    .arg(unit, QString::fromUtf8(info.meaning.data(), qsizetype(info.meaning.size())).toHtmlEscaped());
    }
    html += u"</table>"_s;
    m_calibrationDetail->setHtml(html);
}

void MainWindow::startCalibration()
{
    if (!m_db) {
        warn(tr("Open a database first (File → Open database)."));
        return;
    }
    auto* wizard = new CalibrationWizard(m_profiles->records(), &*m_db, this);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    const qint64 id = currentProfileId();
    wizard->selectProfile(id);
    connect(wizard, &CalibrationWizard::saved, this, [this]() { reload(); });
    wizard->open();
}

void MainWindow::newDatabaseInteractively()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("New database"), u"hybridcal.sqlite"_s, tr("SQLite databases (*.sqlite *.db)"));
    if (path.isEmpty())
        return;
    if (QFileInfo::exists(path) && !m_confirm(tr("%1 exists. Open it instead of creating a new one?").arg(path)))
        return;
    if (auto r = openDatabase(path); !r)
        warn(r.error());
}

void MainWindow::openDatabaseInteractively()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open database"), QString(), tr("SQLite databases (*.sqlite *.db);;All files (*)"));
    if (path.isEmpty())
        return;
    if (auto r = openDatabase(path); !r)
        warn(r.error());
}

void MainWindow::connectPostgresInteractively()
{
    bool ok = false;
    const QString url = QInputDialog::getText(this, tr("Connect to PostgreSQL"), tr("Server URL (postgresql://user@host:port/name):"),
                                              QLineEdit::Normal, u"postgresql://hybridcal@localhost:5432/hybridcal"_s, &ok);
    if (!ok || url.isEmpty())
        return;
    if (!storage::Database::isPostgresUrl(url)) {
        warn(tr("“%1” is not a postgresql:// URL.").arg(url));
        return;
    }
    if (auto r = openDatabase(url); !r)
        warn(r.error());
}

void MainWindow::importSessionInteractively()
{
    const qint64 profile = currentProfileId();
    if (profile == 0) {
        warn(tr("Create or select a machine profile first."));
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Import measurement session"), QString(), tr("Session files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    startImport(core::ImportJobParams::Kind::Session, path, profile);
}

void MainWindow::startImport(core::ImportJobParams::Kind kind, const QString& path, qint64 profileId)
{
    if (!m_db) {
        warn(tr("No database is open."));
        return;
    }
    if (m_import && m_import->isRunning()) {
        warn(tr("An import is still running; wait for it to finish."));
        return;
    }
    // Off the UI thread, on its own connection: a large trace or session never stalls the window.
    delete m_import;
    m_import = new core::ImportJob({kind, m_connectionLocation, path, profileId}, this);
    showMessage(tr("Importing %1…").arg(QFileInfo(path).fileName()));
    connect(m_import, &core::ImportJob::finished, this, [this, kind](const core::ImportJobResult& r) {
        reload();
        showMessage(kind == core::ImportJobParams::Kind::Session ? tr("Imported %1 poses from %2").arg(r.rows).arg(r.fileName)
                                                                : tr("Imported circular test %1 (%2 samples)").arg(r.fileName).arg(r.rows));
        showPage(kind == core::ImportJobParams::Kind::Session ? Page::Sessions : Page::CircularTests);
        emit importFinished(r.id);
    });
    connect(m_import, &core::ImportJob::failed, this, [this](const QString& message) {
        showMessage(tr("Import refused; nothing was stored"));
        warn(message);
        emit importFailed(message);
    });
    m_import->start();
}

void MainWindow::importTraceInteractively()
{
    const qint64 profile = currentProfileId();
    if (profile == 0) {
        warn(tr("Create or select a machine profile first."));
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Import circular-test trace"), QString(), tr("Trace files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    startImport(core::ImportJobParams::Kind::Trace, path, profile);
}

bool MainWindow::discardProfileEdits()
{
    if (!m_profileEditor->isModified())
        return true;
    if (!m_confirm(tr("The machine profile “%1” has unsaved changes. Discard them?").arg(m_profileEditor->profile().name)))
        return false;
    m_profileEditor->setModified(false);
    return true;
}

void MainWindow::selectProfile(qint64 id)
{
    const QSignalBlocker block(m_profileBrowser);
    for (int row = 0; row < m_profiles->rowCount(); ++row)
        if (m_profiles->record(row).id == id) {
            m_profileBrowser->selectSourceRow(row);
            return;
        }
    m_profileBrowser->table()->clearSelection();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!discardProfileEdits()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(u"mainWindow/geometry"_s, saveGeometry());
    settings.setValue(u"mainWindow/state"_s, saveState());
    settings.setValue(u"mainWindow/page"_s, m_pages->currentIndex());
    QMainWindow::closeEvent(event);
}

} // namespace hc::ui
