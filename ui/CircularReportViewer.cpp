#include "ui/CircularReportViewer.h"

#include "solver/CircularAnalysis.h"
#include "storage/Importers.h"
#include "ui/CircularReportPdf.h"
#include "ui/DiagnosticsModel.h"
#include "ui/VerdictModel.h"
#include "ui/Icons.h"
#include "ui/PolarDeviationPlot.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFontMetrics>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QResizeEvent>
#include <QSplitter>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

std::expected<CircularReportEntry, QString> makeReportEntry(const storage::CircularTestRecord& record, const storage::MachineProfile* profile)
{
    auto analysis = solver::analyseTrace(record.trace);
    if (!analysis)
        return std::unexpected(QCoreApplication::translate("hc::ui::CircularReportViewer", "%1: %2")
                                   .arg(record.label, QString::fromStdString(analysis.error().message)));
    CircularReportEntry entry{record, *analysis, std::nullopt, {}, {}};
    // The diagnostics (diagnostics.md) on the profile's geometry and screw pitch (the nominal
    // ones without a profile), in the trace's servo mode; a trace's own pitch comes first.
    solver::DiagnosticsOptions options;
    if (profile) {
        options.geometry = profile->geometry;
        options.pitchMm = profile->screwPitchMm;
    }
    options.mode = record.mode == u"central-leg" ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
    for (const auto& [key, value] : record.trace.notes)
        if (key == "pitch_mm")
            if (const double pitch = QString::fromStdString(value).toDouble(); pitch > 0 && std::isfinite(pitch))
                options.pitchMm = pitch;
    if (auto diagnostics = solver::diagnoseTrace(record.trace, options))
        entry.diagnostics = std::move(*diagnostics);
    else
        entry.diagnosticsError = QString::fromStdString(diagnostics.error().message);
    if (profile)
        entry.verdict = solver::judge(profile->tolerances, entry.analysis, entry.diagnostics ? &*entry.diagnostics : nullptr);
    return entry;
}

CircularReportViewer::CircularReportViewer(QWidget* parent)
    : QWidget(parent), m_plot(new PolarDeviationPlot(this)), m_figures(new CircularFiguresModel(this)),
      m_diagnostics(new DiagnosticsModel(this)), m_verdicts(new VerdictModel(this))
{
    auto* toolbar = new QToolBar(this);
    toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_importAction = toolbar->addAction(workstationIcon(IconKind::ImportTrace), tr("Import trace…"));
    m_importAction->setToolTip(tr("Load a measured circular-test trace (CSV, conventions §4)"));
    // The view's settings on a row of their own: with the file actions on one row they were
    // hidden behind » at 1024 px.
    QToolBar* fileBar = toolbar;
    toolbar = new QToolBar(this);
    toolbar->setObjectName(u"viewerSettings"_s);
    m_centreToggle = new QCheckBox(tr("Remove least-squares circle"), this);
    m_centreToggle->setChecked(true);
    m_centreToggle->setToolTip(tr("Plot the deviation from each direction's least-squares circle (centre and radius), whose peak-to-valley is G, instead of the deviation from the nominal circle about the instrument centre"));
    toolbar->addWidget(m_centreToggle);
    toolbar->addWidget(new QLabel(tr("  Scale:"), this));
    m_scale = new QDoubleSpinBox(this);
    m_scale->setRange(0, 1000);
    m_scale->setDecimals(1);
    m_scale->setSpecialValueText(tr("auto"));
    m_scale->setSuffix(tr(" µm/div"));
    m_scale->setValue(0);
    m_scale->setToolTip(tr("Micrometres per division of the polar plot (auto: fits the largest deviation)"));
    toolbar->addWidget(m_scale);
    toolbar->addSeparator();
    toolbar->addWidget(new QLabel(tr("  Overlay:"), this));
    m_overlay = new QComboBox(this);
    m_overlay->setToolTip(tr("Draw the fitted signature of an axis effect over each test, or the test with the fitted axis effects "
                             "removed: what the machine would draw once they were fixed"));
    m_overlay->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    toolbar->addWidget(m_overlay);
    fileBar->addSeparator();
    m_exportPngAction = fileBar->addAction(workstationIcon(IconKind::ExportPng), tr("Export PNG…"));
    m_exportPdfAction = fileBar->addAction(workstationIcon(IconKind::ExportPdf), tr("Export PDF report…"));

    m_list = new QListWidget(this);
    m_list->setToolTip(tr("Tick the tests to overlay (any two to compare)"));
    m_list->setMaximumHeight(m_list->fontMetrics().height() * 6);
    m_table = new QTableView(this);
    m_table->setModel(m_figures);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->setWordWrap(false);
    m_table->setAlternatingRowColors(true);
    m_table->setSelectionMode(QAbstractItemView::NoSelection);

    m_diagnosticsTable = new QTableView(this);
    m_diagnosticsTable->setModel(m_diagnostics);
    m_diagnosticsTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_diagnosticsTable->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_diagnosticsTable->verticalHeader()->setDefaultSectionSize(m_diagnosticsTable->fontMetrics().height() + 6);
    m_diagnosticsTable->setWordWrap(false);
    m_diagnosticsTable->setAlternatingRowColors(true);
    m_diagnosticsTable->setSelectionMode(QAbstractItemView::NoSelection);
    m_diagnosticsTable->setToolTip(tr("Backlash, servo lag and cyclic error of the plane and of the machine's five axes, with 1σ; "
                                      "a figure the test cannot see shows — (its tooltip says why)"));

    m_verdictTable = new QTableView(this);
    m_verdictTable->setModel(m_verdicts);
    m_verdictTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_verdictTable->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    m_verdictTable->verticalHeader()->setDefaultSectionSize(m_verdictTable->fontMetrics().height() + 6);
    m_verdictTable->setWordWrap(false);
    m_verdictTable->setSelectionMode(QAbstractItemView::NoSelection);
    m_verdictTable->setToolTip(tr("Pass or fail against the machine profile's tolerances, with the margin; "
                                  "unknown where the test cannot see the figure"));

    auto* side = new QWidget(this);
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(new QLabel(tr("Tests shown"), side));
    sideLayout->addWidget(m_list, 1);
    sideLayout->addWidget(new QLabel(tr("ISO 230-4 figures and test conditions"), side));
    sideLayout->addWidget(m_table, 4);
    m_verdictCaption = new QLabel(tr("Tolerances of the machine profile"), side);
    sideLayout->addWidget(m_verdictCaption);
    sideLayout->addWidget(m_verdictTable, 2);
    m_verdictCaption->hide();
    m_verdictTable->hide();
    auto* diagnosticsCaption = new QLabel(tr("Diagnostics (1σ; µm unless noted)"), side);
    diagnosticsCaption->setWordWrap(true);
    sideLayout->addWidget(diagnosticsCaption);
    sideLayout->addWidget(m_diagnosticsTable, 4);

    // Compact where the full names do not fit (1024 px): short row names carrying the unit (the
    // full name in their tooltip), so that a before and an after value fit beside the plot. A
    // diagnostic is never cut to "4.…": the columns share the width but none is narrower than a
    // value ("−173.81 ± 0.02", with its unit where the tests' units differ); narrower than that,
    // the table scrolls.
    {
        const QFontMetrics fm = m_diagnosticsTable->fontMetrics();
        m_fullDiagnosticsWidth = fm.horizontalAdvance(m_diagnostics->rowName(DiagnosticsModel::ResidualS)) + 2 * fm.horizontalAdvance(u"−173.81 ± 0.02 µm/m"_s) + 60;
    }
    m_diagnostics->setCompact(true);
    m_diagnosticsTable->horizontalHeader()->setMinimumSectionSize(m_diagnosticsTable->fontMetrics().horizontalAdvance(u"−173.81 ± 0.02"_s) + 4);
    m_diagnosticsTable->setHorizontalScrollMode(QAbstractItemView::ScrollPerPixel);
    // The tables never collapse beside the plot, and the window fits a screen narrower than
    // 1024 px (the plot, square, needs the height more than the width); from 1024 px on, the
    // figures' names with a before and an after value fit (resizeEvent).
    {
        const QFontMetrics fm = m_table->fontMetrics();
        side->setMinimumWidth(std::min(240, fm.horizontalAdvance(u"Circular deviation G, CCW"_s) + fm.horizontalAdvance(u"−216.30 µm"_s) + 30));
        m_sideWidth = std::min(370, fm.horizontalAdvance(u"Centre offset, second axis"_s) + 2 * fm.horizontalAdvance(u"−216.30 µm"_s) + 60);
    }
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    m_splitter = splitter;
    splitter->addWidget(m_plot);
    splitter->addWidget(side);
    splitter->setCollapsible(0, false);
    splitter->setCollapsible(1, false);
    splitter->setStretchFactor(0, 1);
    splitter->setStretchFactor(1, 1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(fileBar);
    layout->addWidget(toolbar);
    layout->addWidget(splitter, 1);

    connect(splitter, &QSplitter::splitterMoved, this, [this]() { updateDiagnosticsCompactness(); });
    connect(m_centreToggle, &QCheckBox::toggled, m_plot, &PolarDeviationPlot::setCentreRemoved);
    connect(m_scale, &QDoubleSpinBox::valueChanged, m_plot, &PolarDeviationPlot::setMicronsPerDivision);
    connect(m_overlay, &QComboBox::currentIndexChanged, this, [this] { refresh(); });
    connect(m_importAction, &QAction::triggered, this, &CircularReportViewer::importInteractively);
    connect(m_exportPngAction, &QAction::triggered, this, &CircularReportViewer::exportPngInteractively);
    connect(m_exportPdfAction, &QAction::triggered, this, &CircularReportViewer::exportPdfInteractively);
    connect(m_list, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int row = m_list->row(item);
        if (row >= 0 && row < m_shown.size() && m_shown[row] != (item->checkState() == Qt::Checked)) {
            m_shown[row] = item->checkState() == Qt::Checked;
            refresh();
        }
    });
    refresh();
}

std::expected<void, QString> CircularReportViewer::setTests(const QList<storage::CircularTestRecord>& tests)
{
    m_entries.clear();
    m_shown.clear();
    QStringList errors;
    for (const auto& t : tests) {
        const auto profile = m_profiles ? m_profiles(t.profileId) : std::nullopt;
        auto entry = makeReportEntry(t, profile ? &*profile : nullptr);
        if (!entry) {
            errors << entry.error();
            continue;
        }
        m_entries.append(*entry);
        m_shown.append(true);
    }
    refresh();
    if (!errors.isEmpty())
        return std::unexpected(errors.join(u'\n'));
    return {};
}

std::expected<void, QString> CircularReportViewer::addTest(const storage::CircularTestRecord& test)
{
    const auto profile = m_profiles ? m_profiles(test.profileId) : std::nullopt;
    auto entry = makeReportEntry(test, profile ? &*profile : nullptr);
    if (!entry)
        return std::unexpected(entry.error());
    m_entries.append(*entry);
    m_shown.append(true);
    refresh();
    return {};
}

std::expected<storage::CircularTestRecord, QString> CircularReportViewer::readTrace(const QString& path)
{
    // The same validation as the database import (duplicate rows, size limits, checksum).
    auto imported = storage::readTraceForImport(path);
    if (!imported)
        return std::unexpected(imported.error().toString());
    storage::CircularTestRecord record = std::move(*imported);
    // record.created: the file's recorded date, else the import time (readTraceForImport).
    for (const auto& [key, value] : record.trace.notes) {
        if (key == "temperature_c") {
            bool ok = false;
            const double t = QString::fromStdString(value).toDouble(&ok);
            if (ok)
                record.temperatureC = t;
        }
    }
    return record;
}

void CircularReportViewer::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    const QList<int> sizes = m_splitter->sizes();
    if (sizes.size() == 2 && sizes[1] < m_sideWidth) {
        const int total = sizes[0] + sizes[1];
        const int side = std::min(m_sideWidth, total - m_plot->minimumWidth());
        if (side > sizes[1])
            m_splitter->setSizes({total - side, side});
    }
    updateDiagnosticsCompactness();
}

void CircularReportViewer::updateDiagnosticsCompactness()
{
    const QList<int> sizes = m_splitter->sizes();
    if (sizes.size() == 2)
        m_diagnostics->setCompact(sizes[1] < m_fullDiagnosticsWidth);
}

std::expected<void, QString> CircularReportViewer::addImportedTrace(const storage::CircularTestRecord& record, const QString& path)
{
    if (auto added = addTest(record); !added)
        return added;
    m_lastImportedPath = path;
    emit traceImported(record);
    return {};
}

std::expected<void, QString> CircularReportViewer::importTrace(const QString& path)
{
    auto record = readTrace(path);
    if (!record)
        return std::unexpected(record.error());
    return addImportedTrace(*record, path);
}

void CircularReportViewer::setShown(int index, bool shown)
{
    if (index < 0 || index >= m_shown.size())
        return;
    m_shown[index] = shown;
    refresh();
}

void CircularReportViewer::refresh()
{
    QList<PolarSeries> series;
    QList<CircularReportEntry> shown;
    {
        const QSignalBlocker blocker(m_list);
        m_list->clear();
        for (int i = 0; i < m_entries.size(); ++i) {
            const CircularReportEntry& e = m_entries[i];
            auto* item = new QListWidgetItem(e.record.label, m_list);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable | Qt::ItemIsSelectable);
            item->setCheckState(m_shown[i] ? Qt::Checked : Qt::Unchecked);
            item->setForeground(PolarDeviationPlot::paletteColour(i));
            if (!m_shown[i])
                continue;
            PolarSeries s;
            s.label = e.record.label;
            s.trace = e.record.trace;
            s.colour = PolarDeviationPlot::paletteColour(i);
            for (const auto& d : e.analysis.directions) {
                const bool ccw = d.direction == model::Direction::Ccw;
                (ccw ? s.ccwCentreOffsetUm : s.cwCentreOffsetUm) = d.centreOffsetUm;
                (ccw ? s.ccwRadiusOffsetUm : s.cwRadiusOffsetUm) = (d.fittedRadiusMm - e.record.trace.radius) * 1000.0;
            }
            series.append(s);
            shown.append(e);
        }
    }
    updateOverlayChoices(shown);
    appendOverlays(shown, series);
    m_plot->setSeries(series);
    QStringList labels;
    for (const auto& e : shown)
        labels << e.record.label;
    m_plot->setTitle(labels.isEmpty() ? tr("Circular test") : tr("Circular test: %1").arg(labels.join(tr(" vs "))));
    m_figures->setEntries(shown);
    m_diagnostics->setEntries(shown);
    m_verdicts->setEntries(shown);
    m_verdictCaption->setVisible(m_verdicts->hasVerdicts());
    m_verdictTable->setVisible(m_verdicts->hasVerdicts());
    const bool any = !shown.isEmpty();
    m_exportPngAction->setEnabled(any);
    m_exportPdfAction->setEnabled(any);
}

void CircularReportViewer::updateOverlayChoices(const QList<CircularReportEntry>& shown)
{
    const QSignalBlocker blocker(m_overlay);
    const QString current = m_overlay->currentData().toString();
    m_overlay->clear();
    m_overlay->addItem(tr("none"), QString());
    m_overlay->addItem(tr("axis effects removed"), QStringLiteral("removed"));
    QStringList names;
    for (const CircularReportEntry& e : shown)
        if (e.diagnostics)
            for (const solver::EffectSignature& sig : e.diagnostics->signatures)
                if (const QString name = QString::fromStdString(sig.name); !names.contains(name))
                    names << name;
    for (const QString& name : names)
        m_overlay->addItem(name, name);
    const int index = m_overlay->findData(current);
    m_overlay->setCurrentIndex(index >= 0 ? index : 0);
}

void CircularReportViewer::appendOverlays(const QList<CircularReportEntry>& shown, QList<PolarSeries>& series) const
{
    const QString choice = m_overlay->currentData().toString();
    if (choice.isEmpty())
        return;
    const qsizetype tests = series.size();
    for (qsizetype i = 0; i < tests && i < shown.size(); ++i) {
        const CircularReportEntry& e = shown[i];
        if (!e.diagnostics)
            continue;
        const solver::TraceDiagnostics& d = *e.diagnostics;
        PolarSeries overlay;
        overlay.colour = series[i].colour.darker(170);
        overlay.trace = e.record.trace;
        overlay.trace.samples.clear();
        if (choice == u"removed") {
            if (d.signatures.empty())
                continue;
            // What the machine would draw without its axis effects: S ± D minus all of them,
            // about the same least-squares circles as the test itself.
            const solver::EffectSignature& all = d.signatures.back();
            for (std::size_t k = 0; k < d.gridDeg.size(); ++k) {
                overlay.trace.samples.push_back({d.gridDeg[k], d.S[k] + d.D[k] - all.ccw[k], model::Direction::Ccw});
                overlay.trace.samples.push_back({d.gridDeg[k], d.S[k] - d.D[k] - all.cw[k], model::Direction::Cw});
            }
            overlay.label = tr("%1, axis effects removed").arg(e.record.label);
            overlay.ccwCentreOffsetUm = series[i].ccwCentreOffsetUm;
            overlay.cwCentreOffsetUm = series[i].cwCentreOffsetUm;
            overlay.ccwRadiusOffsetUm = series[i].ccwRadiusOffsetUm;
            overlay.cwRadiusOffsetUm = series[i].cwRadiusOffsetUm;
        } else {
            const auto it = std::ranges::find_if(d.signatures, [&](const auto& sig) { return QString::fromStdString(sig.name) == choice; });
            if (it == d.signatures.end())
                continue;
            // The signature itself, about the nominal circle.
            for (std::size_t k = 0; k < d.gridDeg.size(); ++k) {
                overlay.trace.samples.push_back({d.gridDeg[k], it->ccw[k], model::Direction::Ccw});
                overlay.trace.samples.push_back({d.gridDeg[k], it->cw[k], model::Direction::Cw});
            }
            overlay.label = tr("%1, %2").arg(e.record.label, choice);
        }
        series.append(overlay);
    }
}

std::expected<void, QString> CircularReportViewer::exportPng(const QString& path, int width, int height)
{
    if (const auto saved = m_plot->savePng(path, width, height); !saved)
        return std::unexpected(tr("cannot write the image '%1': %2").arg(QDir::toNativeSeparators(path), saved.error()));
    return {};
}

CircularReportContent CircularReportViewer::reportContent() const
{
    CircularReportContent content;
    content.title = tr("Circular test report");
    content.machine = m_machineName;
    content.entries = m_figures->entries();
    content.calibrationSummary = m_calibrationSummary;
    return content;
}

std::expected<void, QString> CircularReportViewer::exportPdf(const QString& path)
{
    return writeCircularReportPdf(path, *m_plot, reportContent());
}

std::expected<QByteArray, QString> CircularReportViewer::reportPdf()
{
    return makeCircularReportPdf(*m_plot, reportContent());
}

void CircularReportViewer::report(const std::expected<void, QString>& result, const QString& success)
{
    if (!result) {
        QMessageBox::warning(this, tr("Circular test"), result.error());
        emit statusMessage(result.error());
        return;
    }
    emit statusMessage(success);
}

void CircularReportViewer::importInteractively()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import circular-test trace"), QString(),
                                                      tr("Trace files (*.csv);;All files (*)"));
    if (path.isEmpty())
        return;
    importFile(path);
}

void CircularReportViewer::importFile(const QString& path)
{
    // One reading of the file: the importer's job reads, analyses and stores it and hands the
    // stored test back; only without one does the viewer read it.
    if (m_importer && m_importer(path))
        return;
    // Read and validated on a worker: a 200 000-sample trace is megabytes of text.
    delete m_reading;
    m_reading = new core::Job<storage::CircularTestRecord>(
        [path](core::JobContext<core::JobProgress>&) -> core::Result<storage::CircularTestRecord> { return readTrace(path); }, this);
    m_reading->setObjectName(u"readTraceJob"_s);
    auto* job = m_reading.data();
    connect(job, &core::JobBase::succeeded, this,
            [this, job, path]() { report(addImportedTrace(*job->result(), path), tr("Imported %1").arg(QFileInfo(path).fileName())); });
    connect(job, &core::JobBase::failed, this, [this](const QString& message) { report(std::unexpected(message), {}); });
    emit statusMessage(tr("Reading %1…").arg(QFileInfo(path).fileName()));
    job->start();
}

void CircularReportViewer::exportPngInteractively()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export polar plot"), u"circular-test.png"_s, tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    report(exportPng(path), tr("Saved %1").arg(QDir::toNativeSeparators(path)));
}

void CircularReportViewer::exportPdfInteractively()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export PDF report"), u"circular-test.pdf"_s, tr("PDF documents (*.pdf)"));
    if (path.isEmpty())
        return;
    report(exportPdf(path), tr("Saved %1").arg(QDir::toNativeSeparators(path)));
}

} // namespace hc::ui
