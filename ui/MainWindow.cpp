#include "ui/MainWindow.h"

#include "ui/wizard/CalibrationWizard.h"
#include "ui/CircularReportViewer.h"
#include "ui/ForeignTraceDialog.h"
#include "ui/ImportDialog.h"
#include "storage/CircularTestRepository.h"
#include "storage/CalibrationRepository.h"
#include "storage/SessionRepository.h"
#include "storage/CsvReader.h"
#include "storage/TraceFile.h"
#include "ui/HelpBrowser.h"
#include "ui/Icons.h"
#include "ui/Language.h"
#include "ui/ProfileEditor.h"
#include "ui/RecordBrowser.h"

#include <QAction>
#include <QCloseEvent>
#include <QCryptographicHash>
#include <QFile>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QActionGroup>
#include <QStatusBar>
#include <QToolButton>
#include <QToolBar>

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

MainWindow::MainWindow(const QString& databaseLocation, QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("HybridCal — calibration workstation"));
    setObjectName(u"MainWindow"_s);
    setWindowIcon(workstationIcon(IconKind::Application));
    m_confirm = [this](const QString& question) {
        return QMessageBox::question(this, tr("HybridCal"), question, QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes;
    };

    m_profilesPage = new ProfilesPage;
    m_sessionsPage = new SessionsPage;
    m_calibrationsPage = new CalibrationsPage;
    m_testsPage = new CircularTestsPage;
    m_historyPage = new HistoryPage;
    m_profilesPage->setConfirmation(m_confirm);
    m_testsPage->setMachineNames([this](qint64 profileId) { return m_profilesPage->profileName(profileId); });
    m_testsPage->setMachineProfiles([this](qint64 profileId) { return m_profilesPage->profile(profileId); });

    m_navigation = new QListWidget;
    m_navigation->setObjectName(u"navigation"_s);
    m_navigation->addItems({tr("Machine profiles"), tr("Sessions"), tr("Calibrations"), tr("Circular tests"), tr("Machine history")});
    m_navigation->setMaximumWidth(200);
    m_navigation->setMinimumWidth(150);
    m_navigation->setIconSize(QSize(22, 22));
    const char* icons[] = {"preferences-system", "view-list-details", "applications-science", "view-statistics", "x-office-calendar"};
    for (int i = 0; i < 5; ++i)
        m_navigation->item(i)->setIcon(QIcon::fromTheme(QString::fromLatin1(icons[i])));
    m_pages = new QStackedWidget;
    m_pages->addWidget(m_profilesPage);
    m_pages->addWidget(m_sessionsPage);
    m_pages->addWidget(m_calibrationsPage);
    m_pages->addWidget(m_testsPage);
    m_pages->addWidget(m_historyPage);
    connect(m_navigation, &QListWidget::currentRowChanged, m_pages, &QStackedWidget::setCurrentIndex);

    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(m_navigation);
    splitter->addWidget(m_pages);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({170, 1100});
    setCentralWidget(splitter);

    m_databaseLabel = new QLabel(this);
    m_cancelImport = new QToolButton(this);
    m_cancelImport->setObjectName(u"cancelImport"_s);
    m_cancelImport->setText(tr("Cancel import"));
    m_cancelImport->setToolTip(tr("Stop the running import before it stores anything"));
    m_cancelImport->hide();
    connect(m_cancelImport, &QToolButton::clicked, this, [this]() {
        if (m_import)
            m_import->cancel();
    });
    statusBar()->addPermanentWidget(m_cancelImport);
    statusBar()->addPermanentWidget(m_databaseLabel);
    createActions();

    connect(m_profilesPage, &ProfilesPage::statusMessage, this, &MainWindow::showMessage);
    connect(m_profilesPage, &ProfilesPage::profilesChanged, this, &MainWindow::reloadDependentPages);
    connect(m_testsPage, &CircularTestsPage::statusMessage, this, &MainWindow::showMessage);
    connect(m_calibrationsPage, &CalibrationsPage::statusMessage, this, &MainWindow::showMessage);
    connect(m_historyPage, &HistoryPage::statusMessage, this, &MainWindow::showMessage);
    connect(m_sessionsPage, &SessionsPage::calibrateRequested, this, [this](qint64 id) { calibrateStoredSession(id); });
    connect(m_calibrationsPage, &CalibrationsPage::openRequested, this, [this](qint64 id) { openStoredCalibration(id); });
    connect(m_testsPage, &CircularTestsPage::testLinked, this, [this](qint64) {
        if (auto reloaded = m_calibrationsPage->reload(); !reloaded)
            warn(reloaded.error());
    });
    // A calibration verified, exported or rejected: the tests page shows which test verifies it.
    connect(m_calibrationsPage, &CalibrationsPage::calibrationChanged, this, [this](qint64) {
        if (auto reloaded = m_testsPage->reload(); !reloaded)
            warn(reloaded.error());
    });
    // A trace imported from the viewer's toolbar is stored like one from the File menu, and the
    // stored test is shown in the viewer (one job reads, analyses and stores it).
    connect(m_testsPage, &CircularTestsPage::importRequested, this, [this](const QString& path, bool* handled) {
        const qint64 profile = m_profilesPage->currentProfileId();
        if (profile == 0 || !m_db) {
            showMessage(tr("Trace shown but not stored: select a machine profile to store imported traces"));
            return; // the viewer reads and shows it itself
        }
        *handled = true;
        startImport(core::ImportJobParams::Kind::Trace, path, profile, true);
    });

    QSettings settings;
    restoreState(settings.value(u"mainWindow/state"_s).toByteArray());
    if (!restoreGeometry(settings.value(u"mainWindow/geometry"_s).toByteArray())) {
        // First start: maximised (the plots want the room), with a size for "restore down" that
        // never exceeds the screen (a 1024×700 panel).
        QSize size(1280, 820);
        if (const QScreen* shown = screen())
            size = size.boundedTo(shown->availableGeometry().size());
        resize(size);
        setWindowState(windowState() | Qt::WindowMaximized);
    }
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
    file->addAction(workstationIcon(IconKind::ImportTrace), tr("Import a trace from another instr&ument…"), this,
                    &MainWindow::importForeignTraceInteractively);
    file->addAction(reportViewer()->exportPdfAction());
    // The complete report of the calibration selected on the calibrations page.
    file->addAction(m_calibrationsPage->reportAction());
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
    const QString names[] = {tr("Machine &profiles"), tr("&Sessions"), tr("&Calibrations"), tr("Circular &tests"), tr("Machine &history")};
    for (int i = 0; i < 5; ++i) {
        QAction* a = view->addAction(names[i], this, [this, i]() { showPage(Page(i)); });
        a->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + i)));
    }

    QMenu* settingsMenu = menuBar()->addMenu(tr("&Settings"));
    QMenu* language = settingsMenu->addMenu(tr("&Language"));
    auto* languages = new QActionGroup(language);
    const QString chosen = languageSetting();
    const QList<QPair<QString, QString>> choices{{QString(), tr("As the &system")}, {u"en"_s, u"&English"_s}, {u"de"_s, u"&Deutsch"_s}};
    for (const auto& [code, name] : choices) {
        QAction* a = language->addAction(name);
        a->setCheckable(true);
        a->setChecked(code == chosen);
        a->setData(code);
        languages->addAction(a);
        connect(a, &QAction::triggered, this, [this, code]() {
            setLanguageSetting(code);
            showMessage(tr("The language changes when HybridCal starts again."));
        });
    }

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* contents = help->addAction(QIcon::fromTheme(u"help-contents"_s), tr("HybridCal &help"), this, [this]() {
        auto* browser = new HelpBrowser(u"index.html"_s, this);
        browser->setAttribute(Qt::WA_DeleteOnClose);
        browser->show();
    });
    contents->setShortcut(QKeySequence::HelpContents);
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
    setPagesDatabase(nullptr);
    m_db.reset();
    m_db.emplace(std::move(*db));
    m_connectionLocation = location; // with its password: worker threads open their own connections
    setPagesDatabase(&*m_db);
    const QString shown = storage::Database::isPostgresUrl(location) ? m_db->location() : QDir::toNativeSeparators(location);
    m_databaseLabel->setText(tr("Database: %1").arg(shown));
    reload();
    showMessage(tr("Opened %1").arg(shown));
    emit databaseChanged(location);
    return {};
}

void MainWindow::setPagesDatabase(storage::Database* database)
{
    m_profilesPage->setDatabase(database);
    m_sessionsPage->setDatabase(database);
    m_calibrationsPage->setDatabase(database, database ? m_connectionLocation : QString());
    m_testsPage->setDatabase(database, database ? m_connectionLocation : QString());
    m_calibrationsPage->setDatabaseLocation(database ? m_connectionLocation : QString());
    m_historyPage->setDatabaseLocation(database ? m_connectionLocation : QString());
}

void MainWindow::updateHistoryProfiles()
{
    QList<QPair<qint64, QString>> profiles;
    for (const auto& p : m_profilesPage->model()->records())
        profiles.append({p.id, p.name});
    m_historyPage->setProfiles(profiles);
}

void MainWindow::reload()
{
    if (!m_db)
        return;
    QStringList problems;
    for (const auto& reloaded : {m_profilesPage->reload(), m_sessionsPage->reload(), m_calibrationsPage->reload(), m_testsPage->reload()})
        if (!reloaded)
            problems << reloaded.error();
    updateHistoryProfiles();
    if (!problems.isEmpty())
        showMessage(problems.join(u"; "_s));
}

void MainWindow::reloadDependentPages()
{
    QStringList problems;
    for (const auto& reloaded : {m_sessionsPage->reload(), m_calibrationsPage->reload(), m_testsPage->reload()})
        if (!reloaded)
            problems << reloaded.error();
    updateHistoryProfiles();
    if (!problems.isEmpty())
        showMessage(problems.join(u"; "_s));
}

void MainWindow::showPage(Page page) { m_navigation->setCurrentRow(int(page)); }
MainWindow::Page MainWindow::currentPage() const { return Page(m_pages->currentIndex()); }

RecordBrowser* MainWindow::browser(Page page) const
{
    switch (page) {
    case Page::Profiles: return m_profilesPage->browser();
    case Page::Sessions: return m_sessionsPage->browser();
    case Page::Calibrations: return m_calibrationsPage->browser();
    case Page::CircularTests: return m_testsPage->browser();
    case Page::History: return nullptr;
    }
    return nullptr;
}

ProfileEditor* MainWindow::profileEditor() const { return m_profilesPage->editor(); }

void MainWindow::setConfirmation(std::function<bool(const QString&)> confirm)
{
    m_confirm = std::move(confirm);
    m_profilesPage->setConfirmation(m_confirm);
}

void MainWindow::setUnsavedChoice(std::function<ProfilesPage::UnsavedChoice(const QString&)> choose)
{
    m_profilesPage->setUnsavedChoice(std::move(choose));
}

void MainWindow::showMessage(const QString& text) { statusBar()->showMessage(text, 8000); }

void MainWindow::warn(const QString& text)
{
    showMessage(text);
    QMessageBox::warning(this, tr("HybridCal"), text);
}

std::expected<qint64, QString> MainWindow::saveProfile(const storage::MachineProfile& profile) { return m_profilesPage->saveProfile(profile); }
std::expected<qint64, QString> MainWindow::duplicateProfile(qint64 id) { return m_profilesPage->duplicateProfile(id); }
std::expected<void, QString> MainWindow::deleteProfile(qint64 id) { return m_profilesPage->deleteProfile(id); }
void MainWindow::openTests(const QList<qint64>& ids) { m_testsPage->openTests(ids); }

void MainWindow::startCalibration()
{
    if (!m_db) {
        warn(tr("Open a database first (File → Open database)."));
        return;
    }
    auto* wizard = new CalibrationWizard(m_profilesPage->model()->records(), &*m_db, this);
    wizard->setDatabaseLocation(m_connectionLocation);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    const qint64 id = m_profilesPage->currentProfileId();
    wizard->selectProfile(id);
    connect(wizard, &CalibrationWizard::saved, this, [this]() { reload(); });
    wizard->open();
}

CalibrationWizard* MainWindow::calibrateStoredSession(qint64 sessionId)
{
    if (!m_db) {
        warn(tr("Open a database first (File → Open database)."));
        return nullptr;
    }
    const auto session = storage::SessionRepository(*m_db).get(sessionId);
    if (!session) {
        warn(session.error().toString());
        return nullptr;
    }
    auto* wizard = new CalibrationWizard(m_profilesPage->model()->records(), &*m_db, this);
    wizard->setDatabaseLocation(m_connectionLocation);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    if (auto opened = wizard->openStoredSession(*session); !opened) {
        delete wizard;
        warn(tr("Session %1 cannot be calibrated: %2").arg(sessionId).arg(opened.error()));
        return nullptr;
    }
    connect(wizard, &CalibrationWizard::saved, this, [this]() { reload(); });
    wizard->open();
    return wizard;
}

CalibrationWizard* MainWindow::openStoredCalibration(qint64 calibrationId)
{
    if (!m_db) {
        warn(tr("Open a database first (File → Open database)."));
        return nullptr;
    }
    const auto calibration = storage::CalibrationRepository(*m_db).get(calibrationId);
    if (!calibration) {
        warn(calibration.error().toString());
        return nullptr;
    }
    auto* wizard = new CalibrationWizard(m_profilesPage->model()->records(), &*m_db, this);
    wizard->setDatabaseLocation(m_connectionLocation);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    if (auto opened = wizard->openStoredCalibration(*calibration); !opened) {
        delete wizard;
        warn(tr("Calibration %1 cannot be opened in the wizard: %2").arg(calibrationId).arg(opened.error()));
        return nullptr;
    }
    // What the wizard links or exports changes the lists.
    connect(wizard, &QDialog::finished, this, [this]() { reload(); });
    connect(wizard, &CalibrationWizard::saved, this, [this]() { reload(); });
    wizard->open();
    return wizard;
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
    const qint64 profile = m_profilesPage->currentProfileId();
    if (profile == 0) {
        warn(tr("Create or select a machine profile first."));
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Import measurement session"), QString(), tr("Session files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    importWithQuestions(core::ImportJobParams::Kind::Session, path);
}

std::expected<QList<qint64>, QString> MainWindow::storedCopiesOf(core::ImportJobParams::Kind kind, const QString& path)
{
    if (!m_db)
        return QList<qint64>{};
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::unexpected(tr("%1 cannot be read: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    QCryptographicHash hash(QCryptographicHash::Sha256);
    // A session assembled from the machine's recordings is stored with the recordings' checksum
    // (its `# recordings_sha256:` line), not the file's: the header's comment lines are read
    // (and hashed) one by one for it, the rest in blocks.
    QString recordingsSha;
    const bool session = kind == core::ImportJobParams::Kind::Session;
    while (session && !file.atEnd()) {
        const QByteArray line = file.readLine(1 << 16);
        if (line.isEmpty() && file.error() != QFileDevice::NoError)
            return std::unexpected(tr("%1 cannot be read: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
        hash.addData(line);
        const QByteArray text = line.trimmed();
        if (!text.startsWith('#'))
            break;
        static constexpr QByteArrayView kKey = "recordings_sha256:";
        if (const QByteArray rest = text.mid(1).trimmed(); rest.startsWith(kKey)) {
            const QByteArray value = rest.mid(kKey.size()).trimmed().toLower();
            if (value.size() == 64 && std::all_of(value.begin(), value.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); }))
                recordingsSha = QString::fromLatin1(value);
        }
    }
    if (!hash.addData(&file))
        return std::unexpected(tr("%1 cannot be read: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
    const QString sha = QString::fromLatin1(hash.result().toHex());
    const auto ids = session ? storage::SessionRepository(*m_db).findBySha256(sha) : storage::CircularTestRepository(*m_db).findBySha256(sha);
    if (!ids)
        return std::unexpected(ids.error().toString());
    QList<qint64> copies = *ids;
    if (!recordingsSha.isEmpty() && recordingsSha != sha) {
        const auto same = storage::SessionRepository(*m_db).findBySha256(recordingsSha);
        if (!same)
            return std::unexpected(same.error().toString());
        for (const qint64 id : *same)
            if (!copies.contains(id))
                copies.append(id);
        std::sort(copies.begin(), copies.end());
    }
    return copies;
}

void MainWindow::importWithQuestions(core::ImportJobParams::Kind kind, const QString& path,
                                     std::optional<storage::ForeignTraceMapping> foreignMapping, const QString& secondPath)
{
    if (!m_db) {
        warn(tr("No database is open."));
        return;
    }
    const auto copies = storedCopiesOf(kind, path);
    if (!copies) {
        warn(copies.error());
        return;
    }
    const bool session = kind == core::ImportJobParams::Kind::Session;
    ImportDialog dialog(session ? ImportDialog::Kind::Session : ImportDialog::Kind::Trace, QFileInfo(path).fileName(),
                        m_profilesPage->model()->records(), m_profilesPage->currentProfileId(), *copies, this);
    const int outcome = m_askImport ? m_askImport(dialog) : dialog.exec();
    if (outcome == ImportDialog::OpenExisting) {
        const qint64 id = dialog.existingId();
        if (session) {
            showPage(Page::Sessions);
            for (int row = 0; row < m_sessionsPage->model()->rowCount(); ++row)
                if (m_sessionsPage->model()->record(row).id == id)
                    m_sessionsPage->browser()->selectSourceRow(row);
        } else {
            showPage(Page::CircularTests);
            for (int row = 0; row < m_testsPage->model()->rowCount(); ++row)
                if (m_testsPage->model()->record(row).id == id)
                    m_testsPage->browser()->selectSourceRow(row);
        }
        showMessage(session ? tr("Opened the stored session %1: the file was not imported again").arg(id)
                            : tr("Opened the stored circular test %1: the file was not imported again").arg(id));
        return;
    }
    if (outcome != QDialog::Accepted || dialog.profileId() == 0)
        return;
    startImport(kind, path, dialog.profileId(), false, std::move(foreignMapping), secondPath, dialog.operatorName());
}

void MainWindow::startImport(core::ImportJobParams::Kind kind, const QString& path, qint64 profileId, bool showInViewer,
                             std::optional<storage::ForeignTraceMapping> foreignMapping, const QString& secondPath,
                             const QString& operatorName)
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
    delete m_import; // a finished one; deleting never waits
    m_import = core::makeImportJob({kind, m_connectionLocation, path, profileId, std::move(foreignMapping), secondPath, operatorName}, this);
    core::ImportJob* job = m_import;
    showMessage(tr("Importing %1…").arg(QFileInfo(path).fileName()));
    m_cancelImport->show();
    connect(job, &core::JobBase::succeeded, this, [this, kind, job, path, showInViewer]() {
        const core::ImportJobResult& r = *job->result();
        reload();
        if (showInViewer && r.trace)
            if (const auto shown = m_testsPage->viewer()->addImportedTrace(*r.trace, path); !shown)
                warn(shown.error());
        showMessage(kind == core::ImportJobParams::Kind::Session ? tr("Imported %1 poses from %2").arg(r.rows).arg(r.fileName)
                                                                : tr("Imported circular test %1 (%2 samples)").arg(r.fileName).arg(r.rows));
        showPage(kind == core::ImportJobParams::Kind::Session ? Page::Sessions : Page::CircularTests);
        emit importFinished(r.id);
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) {
        showMessage(tr("Import refused; nothing was stored"));
        warn(message);
        emit importFailed(message);
    });
    connect(job, &core::JobBase::canceled, this, [this]() {
        const QString message = tr("Import canceled; nothing was stored");
        showMessage(message);
        emit importFailed(message);
    });
    connect(job, &core::JobBase::finished, m_cancelImport, &QWidget::hide);
    job->start();
}

void MainWindow::importTraceInteractively()
{
    const qint64 profile = m_profilesPage->currentProfileId();
    if (profile == 0) {
        warn(tr("Create or select a machine profile first."));
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Import circular-test trace"), QString(), tr("Trace files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    importWithQuestions(core::ImportJobParams::Kind::Trace, path);
}

void MainWindow::importForeignTraceInteractively()
{
    const qint64 profile = m_profilesPage->currentProfileId();
    if (profile == 0) {
        warn(tr("Create or select a machine profile first."));
        return;
    }
    const QString path = QFileDialog::getOpenFileName(this, tr("Import a trace from another instrument"), QString(),
                                                      tr("Text files (*.txt *.csv *.dat *.tsv);;All files (*)"));
    if (path.isEmpty())
        return;
    const auto bytes = storage::readWholeFile(path, storage::kTraceFileLimits.maxBytes);
    if (!bytes) {
        warn(bytes.error().toString());
        return;
    }
    // The mapping is remembered per machine profile: one instrument usually measures one machine.
    const QString profileName = m_profilesPage->profileName(profile);
    ForeignTraceDialog dialog(path, *bytes, loadForeignMapping(profileName), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    saveForeignMapping(profileName, dialog.mapping());
    importWithQuestions(core::ImportJobParams::Kind::Trace, path, dialog.mapping(), dialog.secondFile());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!m_profilesPage->discardEdits()) {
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
