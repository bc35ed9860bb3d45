#include "ui/acquire/RecordingsPanel.h"

#include "ui/wizard/WizardSupport.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableWidget>
#include <QVBoxLayout>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

enum Column { Use, Number, Start, End, Pose, Length, Std, Samples, Status, ColumnCount };

QString planName(solver::PlanKind kind)
{
    switch (kind) {
    case solver::PlanKind::Paper:
        return u"paper"_s;
    case solver::PlanKind::Optimal:
        return u"optimal"_s;
    case solver::PlanKind::Task:
        return u"task"_s;
    }
    return {};
}

QString operatorReason() { return RecordingsPanel::tr("excluded by the operator"); }

} // namespace

RecordingsPanel::RecordingsPanel(QWidget* parent) : QWidget(parent)
{
    m_export = new QPushButton(tr("&Export the program…"), this);
    m_export->setObjectName(u"exportProgram"_s);
    m_export->setToolTip(tr("Write the plan as an axis program for the machine, with the operator's pose sheet next to it."));
    m_exportMessage = new QLabel(tr("Run the program on the machine with the ball-bar attached, then load the machine log and the ball-bar "
                                    "log (one per bar when the program changes bars)."),
                                 this);
    m_exportMessage->setWordWrap(true);
    m_exportMessage->setObjectName(u"exportMessage"_s);

    auto edit = [this](const QString& name, const QString& placeholder) {
        auto* e = new QLineEdit(this);
        e->setObjectName(name);
        e->setPlaceholderText(placeholder);
        return e;
    };
    m_machineLog = edit(u"machineLog"_s, tr("machine log (.csv)"));
    // The ball-bar logs in program order: one, or one per bar of a program on several bars.
    m_ballbarLogs = new QListWidget(this);
    m_ballbarLogs->setObjectName(u"ballbarLogs"_s);
    m_ballbarLogs->setToolTip(tr("The ball-bar logs in the order the program ran them: one per bar of a program on several bars"));
    m_ballbarLogs->setSelectionMode(QAbstractItemView::SingleSelection);
    m_ballbarLogs->setTextElideMode(Qt::ElideMiddle);
    m_ballbarLogs->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // the names, the whole path in each tooltip
    m_ballbarLogs->setUniformItemSizes(true);
    // As tall as the three rows beside it (the machine log, the program, the load buttons), and
    // never less than three logs (a program on three bars) without scrolling.
    m_ballbarLogs->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Ignored);
    m_ballbarLogs->setMinimumHeight(3 * (m_ballbarLogs->fontMetrics().lineSpacing() + 2) + 2 * m_ballbarLogs->frameWidth() + 2);
    auto logButton = [this](const QString& name, const QString& text, const QString& tip) {
        auto* b = new QPushButton(text, this);
        b->setObjectName(name);
        b->setToolTip(tip);
        return b;
    };
    m_addLog = logButton(u"addBallbarLog"_s, tr("Add…"), tr("Add ball-bar logs after the ones listed"));
    m_removeLog = logButton(u"removeBallbarLog"_s, tr("Remove"), tr("Remove the selected ball-bar log"));
    m_logUp = logButton(u"ballbarLogUp"_s, tr("Up"), tr("Run the selected log earlier"));
    m_logDown = logButton(u"ballbarLogDown"_s, tr("Down"), tr("Run the selected log later"));
    m_program = edit(u"programPath"_s, tr("program (.nc), to match the poses"));
    auto browse = [this](QLineEdit* target, const QString& title, const QString& filter) {
        auto* b = new QPushButton(tr("…"), this);
        b->setToolTip(title);
        b->setMaximumWidth(b->fontMetrics().horizontalAdvance(u"…"_s) + 24);
        connect(b, &QPushButton::clicked, this, [this, target, title, filter]() {
            const QString start = target->text().isEmpty() ? defaultProgramFolder() : QFileInfo(target->text()).absolutePath();
            const QString p = QFileDialog::getOpenFileName(this, title, start, filter);
            if (!p.isEmpty())
                target->setText(p);
        });
        return b;
    };
    m_load = new QPushButton(tr("&Load recordings"), this);
    m_load->setObjectName(u"loadRecordings"_s);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(u"cancelLoad"_s);
    m_cancel->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    m_progress->setTextVisible(false);
    m_progress->setMinimumWidth(40);
    m_progress->setObjectName(u"loadProgress"_s);
    // Shown only while a load runs; its place in the row is kept so nothing moves.
    QSizePolicy keepPlace = m_progress->sizePolicy();
    keepPlace.setRetainSizeWhenHidden(true);
    m_progress->setSizePolicy(keepPlace);
    m_progress->hide();
    m_reading = new QComboBox(this);
    m_reading->setObjectName(u"plotReading"_s);
    for (int k = 0; k < model::kMachineReadingCount; ++k)
        m_reading->addItem(RecordingPlot::readingName(k), k);
    m_reading->setCurrentIndex(5);
    m_reading->setToolTip(tr("The machine reading drawn on the right axis"));

    auto* grid = new QGridLayout;
    grid->addWidget(m_export, 0, 0);
    grid->addWidget(m_exportMessage, 0, 1, 1, 5);
    grid->addWidget(new QLabel(tr("Machine log:"), this), 1, 0);
    grid->addWidget(m_machineLog, 1, 1);
    grid->addWidget(browse(m_machineLog, tr("The controller's axis log"), tr("Machine logs (*.csv)")), 1, 2);
    auto* logsLabel = new QLabel(tr("Ball-bar logs:"), this);
    logsLabel->setBuddy(m_ballbarLogs);
    grid->addWidget(logsLabel, 1, 3, Qt::AlignTop);
    grid->addWidget(m_ballbarLogs, 1, 4, 3, 1);
    auto* logButtons = new QGridLayout;
    logButtons->setSpacing(2);
    logButtons->addWidget(m_addLog, 0, 0);
    logButtons->addWidget(m_removeLog, 0, 1);
    logButtons->addWidget(m_logUp, 1, 0);
    logButtons->addWidget(m_logDown, 1, 1);
    grid->addLayout(logButtons, 1, 5, 3, 1, Qt::AlignTop);
    grid->addWidget(new QLabel(tr("Program:"), this), 2, 0);
    grid->addWidget(m_program, 2, 1);
    grid->addWidget(browse(m_program, tr("The program that was run (matches the dwells to the poses)"),
                           tr("Programs (*.nc *.ngc *.txt);;All files (*)")),
                    2, 2);
    auto* loadRow = new QHBoxLayout;
    loadRow->addWidget(m_load);
    loadRow->addWidget(m_cancel);
    loadRow->addWidget(m_progress, 1);
    loadRow->addWidget(new QLabel(tr("Plot:"), this));
    loadRow->addWidget(m_reading);
    grid->addLayout(loadRow, 3, 0, 1, 3);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(4, 1);

    m_plot = new RecordingPlot(this);
    m_dwells = new QTableWidget(0, ColumnCount, this);
    m_dwells->setObjectName(u"dwellTable"_s);
    m_dwells->setHorizontalHeaderLabels({tr("Use"), tr("Dwell"), tr("Start (s)"), tr("End (s)"), tr("Pose"), tr("Length (mm)"),
                                         tr("Std (µm)"), tr("Samples"), tr("Status")});
    m_dwells->verticalHeader()->hide();
    m_dwells->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_dwells->horizontalHeader()->setSectionResizeMode(Status, QHeaderView::Stretch);
    m_dwells->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_dwells->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_dwells->setWordWrap(false); // a long reason is elided; its tooltip says it whole
    auto* split = new QSplitter(Qt::Vertical, this);
    split->addWidget(m_plot);
    split->addWidget(m_dwells);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    split->setChildrenCollapsible(false);
    split->setSizes({330, 220});

    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_summary->setObjectName(u"recordingSummary"_s);
    m_accept = new QPushButton(tr("Use this &session"), this);
    m_accept->setObjectName(u"acceptRecordings"_s);
    m_accept->setEnabled(false);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(m_summary, 1);
    bottom->addWidget(m_accept);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(grid);
    layout->addWidget(split, 1);
    layout->addLayout(bottom);

    connect(m_export, &QPushButton::clicked, this, [this]() { chooseExport(); });
    connect(m_load, &QPushButton::clicked, this, [this]() { load(m_machineLog->text(), ballbarLogs(), m_program->text()); });
    connect(m_addLog, &QPushButton::clicked, this, [this]() { addBallbarLogs(); });
    connect(m_removeLog, &QPushButton::clicked, this, [this]() {
        delete m_ballbarLogs->currentItem();
        updateLogButtons();
    });
    connect(m_logUp, &QPushButton::clicked, this, [this]() { moveBallbarLog(-1); });
    connect(m_logDown, &QPushButton::clicked, this, [this]() { moveBallbarLog(+1); });
    connect(m_ballbarLogs, &QListWidget::currentRowChanged, this, [this]() { updateLogButtons(); });
    updateLogButtons();
    connect(m_cancel, &QPushButton::clicked, this, [this]() { cancelLoad(); });
    connect(m_reading, &QComboBox::currentIndexChanged, this, [this]() { m_plot->setMachineReading(m_reading->currentData().toInt()); });
    connect(m_dwells, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (!m_filling && item->column() == Use)
            updateDwells();
    });
    connect(m_accept, &QPushButton::clicked, this, [this]() {
        const auto s = session();
        if (!s) {
            message(s.error(), true);
            return;
        }
        emit accepted(*s);
    });
}

QStringList RecordingsPanel::ballbarLogs() const
{
    QStringList logs;
    for (int i = 0; i < m_ballbarLogs->count(); ++i)
        logs << m_ballbarLogs->item(i)->data(Qt::UserRole).toString();
    return logs;
}

void RecordingsPanel::setBallbarLogs(const QStringList& logs)
{
    m_ballbarLogs->clear();
    for (const QString& log : logs) {
        auto* item = new QListWidgetItem(m_ballbarLogs);
        item->setData(Qt::UserRole, log);
        item->setToolTip(QDir::toNativeSeparators(log));
    }
    updateLogButtons();
}

void RecordingsPanel::addBallbarLogs()
{
    const QStringList logs = ballbarLogs();
    const QString start = logs.isEmpty() ? (m_machineLog->text().isEmpty() ? defaultProgramFolder() : QFileInfo(m_machineLog->text()).absolutePath())
                                         : QFileInfo(logs.back()).absolutePath();
    QStringList chosen = QFileDialog::getOpenFileNames(this, tr("The ball-bar's streams, in the order the program ran them"), start,
                                                       tr("Ball-bar logs (*.csv)"));
    // Several chosen at once come in name order (b-100.csv, b-150.csv …): put them in program
    // order with Up and Down if they differ.
    chosen.sort();
    if (!chosen.isEmpty())
        setBallbarLogs(logs + chosen);
}

void RecordingsPanel::moveBallbarLog(int by)
{
    const int from = m_ballbarLogs->currentRow(), to = from + by;
    if (from < 0 || to < 0 || to >= m_ballbarLogs->count())
        return;
    QListWidgetItem* item = m_ballbarLogs->takeItem(from);
    m_ballbarLogs->insertItem(to, item);
    m_ballbarLogs->setCurrentRow(to);
    updateLogButtons();
}

void RecordingsPanel::updateLogButtons()
{
    // Numbered in program order (after a move or a removal too).
    for (int i = 0; i < m_ballbarLogs->count(); ++i) {
        QListWidgetItem* item = m_ballbarLogs->item(i);
        item->setText(u"%1. %2"_s.arg(i + 1).arg(QFileInfo(item->data(Qt::UserRole).toString()).fileName()));
    }
    const int row = m_ballbarLogs->currentRow();
    m_removeLog->setEnabled(row >= 0);
    m_logUp->setEnabled(row > 0);
    m_logDown->setEnabled(row >= 0 && row + 1 < m_ballbarLogs->count());
}

QString RecordingsPanel::defaultProgramFolder()
{
    QString base = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (base.isEmpty())
        base = QDir::homePath();
    const QString folder = QDir(base).filePath(u"HybridCal/programs"_s);
    if (QDir().mkpath(folder))
        return folder;
    return QDir(base).exists() ? base : QDir::homePath();
}

void RecordingsPanel::setSetup(const MachineRunSetup& setup)
{
    m_setup = setup;
    m_export->setEnabled(m_setup.plan.has_value());
}

void RecordingsPanel::message(const QString& text, bool error)
{
    m_summary->setText(error ? u"<span style='color:#b00020'>%1</span>"_s.arg(text.toHtmlEscaped()) : text.toHtmlEscaped());
}

void RecordingsPanel::chooseExport()
{
    const QString name = defaultOutputName(m_setup.profile.name, u"nc"_s);
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the measurement program"), QDir(defaultProgramFolder()).filePath(name),
                                                      tr("Programs (*.nc)"));
    if (!path.isEmpty())
        exportProgramTo(path);
}

void RecordingsPanel::exportProgramTo(const QString& programPath)
{
    if (!m_setup.plan) {
        m_exportMessage->setText(tr("Go back and compute a plan first."));
        return;
    }
    core::ProgramExportParams p;
    p.geometry = m_setup.profile.geometry;
    p.plan = *m_setup.plan;
    p.planName = planName(m_setup.planOptions.kind);
    p.tiltLimitDeg = m_setup.planOptions.tiltLimitDeg;
    p.centre = m_setup.centre;
    p.barLengthMm = m_setup.planOptions.radius;
    p.profileName = m_setup.profile.name;
    p.settings = m_setup.profile.program;
    p.predictedP95Um = m_setup.predictedP95Um;
    // Exported before the plan page's prediction finished: the job makes the same one (the plan
    // page's noise and centre), never the UI thread.
    solver::PredictionOptions prediction;
    prediction.noise.ballbarUm = prediction.noise.actuatorUm = m_setup.profile.ballbar.accuracyUm;
    p.predictWhenMissing = prediction;
    p.predictionCentre = m_setup.planOptions.centre;
    p.programPath = programPath;
    const QFileInfo info(programPath);
    p.posesPath = info.absoluteDir().filePath(info.completeBaseName() + u"-poses.csv"_s);
    delete m_exportJob;
    m_exportJob = core::makeProgramExportJob(std::move(p), this);
    core::ProgramExportJob* job = m_exportJob;
    connect(job, &core::JobBase::succeeded, this, [this, job]() {
        const core::ProgramExportResult& r = *job->result();
        QString text = tr("%1 written (%2 poses, %3 min), pose sheet %4.")
                           .arg(QDir::toNativeSeparators(r.programPath))
                           .arg(r.poses)
                           .arg(formatNumber(r.runSeconds / 60.0, 1), QFileInfo(r.posesPath).fileName());
        if (r.barChanges > 0) {
            QStringList bars;
            for (const double b : r.barsMm)
                bars << QLocale().toString(b, 'g', 6);
            text += u' '
                    + tr("It runs on %1 bars in this order: %2 mm, with %n bar change(s), two operator stops (M00) each; the time includes "
                         "the changes' rapids, not the stops.",
                         nullptr, r.barChanges)
                          .arg(r.barsMm.size())
                          .arg(bars.join(u", "_s));
        }
        m_exportMessage->setText(text);
        m_program->setText(r.programPath);
        m_export->setEnabled(true);
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& why) {
        m_exportMessage->setText(u"<span style='color:#b00020'>%1</span>"_s.arg(tr("Nothing was written: %1").arg(why).toHtmlEscaped()));
        m_export->setEnabled(true);
    });
    m_export->setEnabled(false);
    m_exportMessage->setText(tr("Writing %1…").arg(info.fileName()));
    job->start();
}

void RecordingsPanel::load(const QString& machineLog, const QStringList& ballbarLogs, const QString& program)
{
    QStringList logs;
    for (const QString& log : ballbarLogs)
        if (!log.trimmed().isEmpty())
            logs << log.trimmed();
    m_machineLog->setText(machineLog);
    if (logs != this->ballbarLogs())
        setBallbarLogs(logs);
    m_program->setText(program);
    m_loaded.reset();
    m_plot->clear();
    m_dwells->setRowCount(0);
    m_accept->setEnabled(false);
    emit discarded();
    if (machineLog.trimmed().isEmpty() || logs.isEmpty()) {
        message(tr("Choose the machine log and the ball-bar log first."), true);
        return;
    }
    core::RecordingAssemblyParams p;
    p.machineLog = machineLog.trimmed();
    p.ballbarLog = logs.front();
    p.laterBallbarLogs = logs.mid(1);
    p.program = program.trimmed();
    p.rangeFromProgram = true; // as `assemble` without --range-mm: the program's header range_mm
    p.centre = m_setup.centre;
    delete m_loadJob; // a newer load replaces one still running
    m_loadJob = core::makeRecordingLoadJob(std::move(p), this);
    core::RecordingLoadJob* job = m_loadJob;
    connect(job, &core::JobBase::progressChanged, this, [this, job]() {
        const core::JobProgress progress = job->progress();
        m_progress->setValue(progress.done);
        m_summary->setText(progress.text.toHtmlEscaped() + u"…"_s);
    });
    connect(job, &core::JobBase::succeeded, this, [this, job]() {
        m_loaded = *job->result();
        showLoaded();
    });
    connect(job, &core::JobBase::failed, this, [this](const QString& why) { message(tr("The recordings were not assembled: %1").arg(why), true); });
    connect(job, &core::JobBase::canceled, this, [this]() { message(tr("Loading cancelled; nothing was assembled.")); });
    connect(job, &core::JobBase::finished, this, [this]() {
        m_load->setEnabled(true);
        m_cancel->setEnabled(false);
        m_progress->setValue(0);
        m_progress->hide();
    });
    m_load->setEnabled(false);
    m_cancel->setEnabled(true);
    m_progress->setValue(0);
    m_progress->show();
    message(tr("Reading the recordings…"));
    job->start();
}

void RecordingsPanel::cancelLoad()
{
    if (m_loadJob && m_loadJob->isRunning())
        m_loadJob->cancel();
}

void RecordingsPanel::showLoaded()
{
    const core::RecordingLoadResult& r = *m_loaded;
    m_plot->setRecordings(r);
    m_filling = true;
    m_dwells->setRowCount(static_cast<int>(r.dwells.size()));
    const double calibrated = r.outcome.result.session.nominalLength;
    auto cell = [this](int row, int column, const QString& text, Qt::Alignment align = Qt::AlignRight | Qt::AlignVCenter) {
        auto* item = new QTableWidgetItem(text);
        item->setTextAlignment(align);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
        m_dwells->setItem(row, column, item);
        return item;
    };
    for (int i = 0; i < static_cast<int>(r.dwells.size()); ++i) {
        const core::DwellView& v = r.dwells[static_cast<std::size_t>(i)];
        auto* use = cell(i, Use, QString(), Qt::AlignCenter);
        if (v.measurement >= 0) {
            use->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
            use->setCheckState(Qt::Checked);
        } else {
            use->setFlags(Qt::ItemIsSelectable); // left out by the assembly: not the operator's choice
            use->setCheckState(Qt::Unchecked);
        }
        cell(i, Number, QString::number(i + 1));
        cell(i, Start, formatNumber(v.dwell.start, 2));
        cell(i, End, formatNumber(v.dwell.end, 2));
        cell(i, Pose, v.pose ? QString::number(*v.pose) : u"–"_s);
        const bool samples = v.dwell.ballbarSamples > 0;
        cell(i, Length, samples ? formatNumber(calibrated + 1e-3 * v.dwell.ballbarMeanUm, 5) : u"–"_s);
        cell(i, Std, samples ? formatNumber(v.dwell.ballbarStdUm, 3) : u"–"_s);
        cell(i, Samples, QString::number(v.dwell.ballbarSamples));
        cell(i, Status, v.measurement >= 0 ? tr("measurement %1").arg(v.measurement + 1) : tr("left out: %1").arg(v.leftOutReason),
             Qt::AlignLeft | Qt::AlignVCenter)
            ->setToolTip(v.leftOutReason);
    }
    m_filling = false;
    updateDwells();
}

void RecordingsPanel::setDwellUsed(int dwell, bool used)
{
    if (QTableWidgetItem* item = m_dwells->item(dwell, Use); item && (item->flags() & Qt::ItemIsUserCheckable))
        item->setCheckState(used ? Qt::Checked : Qt::Unchecked);
}

void RecordingsPanel::updateDwells()
{
    if (!m_loaded)
        return;
    const core::RecordingLoadResult& r = *m_loaded;
    std::vector<RecordingPlot::DwellState> states;
    int excluded = 0;
    m_filling = true;
    for (int i = 0; i < static_cast<int>(r.dwells.size()); ++i) {
        const core::DwellView& v = r.dwells[static_cast<std::size_t>(i)];
        if (v.measurement < 0) {
            states.push_back(RecordingPlot::DwellState::LeftOut);
            continue;
        }
        const bool used = m_dwells->item(i, Use)->checkState() == Qt::Checked;
        states.push_back(used ? RecordingPlot::DwellState::Measured : RecordingPlot::DwellState::Excluded);
        excluded += !used;
        m_dwells->item(i, Status)->setText(used ? tr("measurement %1").arg(v.measurement + 1)
                                                : tr("measurement %1, %2").arg(v.measurement + 1).arg(operatorReason()));
    }
    m_filling = false;
    m_plot->setDwellStates(states);

    const solver::AssemblyResult& a = r.outcome.result;
    QStringList parts;
    parts << tr("%n dwell(s) found", nullptr, static_cast<int>(r.dwells.size()))
          << tr("%n measurement(s)", nullptr, static_cast<int>(a.session.measurements.size()) - excluded);
    if (excluded > 0)
        parts << tr("%n excluded by you", nullptr, excluded);
    if (!a.leftOut.empty())
        parts << tr("%n left out", nullptr, static_cast<int>(a.leftOut.size()));
    if (!a.missingPoses.empty()) {
        QStringList poses;
        for (const int p : a.missingPoses)
            poses << QString::number(p);
        parts << tr("poses not measured: %1").arg(poses.join(u", "_s));
    }
    parts << tr("clock offset %1 s").arg(formatNumber(a.clockOffsetSeconds, 3));
    const auto s = session();
    m_accept->setEnabled(s.has_value());
    if (s)
        message(parts.join(u"; "_s) + u"."_s);
    else
        message(parts.join(u"; "_s) + u". "_s + s.error(), true);
}

std::expected<MeasuredSession, QString> RecordingsPanel::session() const
{
    if (!m_loaded)
        return std::unexpected(tr("Load the recordings first."));
    const core::RecordingLoadResult& r = *m_loaded;
    MeasuredSession measured;
    measured.session = r.outcome.result.session;
    measured.source.kind = storage::SessionSource::Kind::Machine;
    measured.source.fileName = r.machineLogName + u" + "_s + r.ballbarLogName;
    for (const auto& [key, value] : measured.session.notes)
        if (key == "recordings_sha256")
            measured.source.sha256 = QString::fromStdString(value);
    for (int i = 0; i < static_cast<int>(r.dwells.size()); ++i) {
        const core::DwellView& v = r.dwells[static_cast<std::size_t>(i)];
        const QTableWidgetItem* use = m_dwells->item(i, Use);
        if (v.measurement >= 0 && use && use->checkState() != Qt::Checked)
            measured.excludedReasons[v.measurement + 1] = operatorReason();
    }
    const int kept = static_cast<int>(measured.session.measurements.size() - measured.excludedReasons.size());
    if (kept < solver::kMinimumAssembledMeasurements)
        return std::unexpected(tr("%1 measurements are used; the identification needs at least %2.").arg(kept).arg(solver::kMinimumAssembledMeasurements));
    return measured;
}

} // namespace hc::ui
