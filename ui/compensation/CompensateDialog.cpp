#include "ui/compensation/CompensateDialog.h"

#include "model/AxisProgram.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

const QColor kBefore(0xd6, 0x27, 0x28); // warm red, as the circular tests' "before"
const QColor kAfter(0x1f, 0x77, 0xb4);  // blue, "after"
const QColor kPath(0x33, 0x33, 0x33);

QString frameKey(const QString& profileName)
{
    const QString name = profileName.isEmpty() ? u"(default geometry)"_s : profileName;
    return u"compensate/frames/"_s + QString::fromLatin1(QUrl::toPercentEncoding(name));
}

QString um(double v) { return QLocale().toString(v, 'f', v < 10 ? 2 : 1) + u" µm"_s; }

QCustomPlot* makePlot(const QString& title, const QString& xLabel, const QString& yLabel, const QString& name)
{
    auto* plot = new QCustomPlot;
    plot->setObjectName(name);
    plot->setMinimumSize(220, 180);
    plot->setAntialiasedElements(QCP::aeAll);
    plot->plotLayout()->insertRow(0);
    plot->plotLayout()->addElement(0, 0, new QCPTextElement(plot, title, QFont(plot->font().family(), 10, QFont::Bold)));
    plot->xAxis->setLabel(xLabel);
    plot->yAxis->setLabel(yLabel);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    return plot;
}

/// Equal scales on both axes around the data, so that the projection is not distorted.
void fitEqual(QCustomPlot* plot, double xMin, double xMax, double yMin, double yMax)
{
    const double cx = (xMin + xMax) / 2, cy = (yMin + yMax) / 2;
    const QRect r = plot->axisRect()->rect();
    const double w = std::max(1, r.width()), h = std::max(1, r.height());
    double sx = std::max(xMax - xMin, 1.0) * 1.1, sy = std::max(yMax - yMin, 1.0) * 1.1;
    // mm per pixel the same both ways
    if (sx / w > sy / h)
        sy = sx / w * h;
    else
        sx = sy / h * w;
    plot->xAxis->setRange(cx - sx / 2, cx + sx / 2);
    plot->yAxis->setRange(cy - sy / 2, cy + sy / 2);
}

} // namespace

CompensateDialog::CompensateDialog(CompensationSource source, QWidget* parent) : QDialog(parent), m_source(std::move(source))
{
    setObjectName(u"compensateDialog"_s);
    setWindowTitle(tr("Compensate a program"));
    QSettings settings;

    // Files
    m_input = new QLineEdit(this);
    m_input->setObjectName(u"compensateInput"_s);
    m_input->setPlaceholderText(tr("tool path: CSV, G-code or APT CL data"));
    m_output = new QLineEdit(this);
    m_output->setObjectName(u"compensateOutput"_s);
    m_output->setPlaceholderText(tr("axis program to write (.nc)"));
    auto* browseIn = new QToolButton(this);
    browseIn->setText(tr("Browse…"));
    auto* browseOut = new QToolButton(this);
    browseOut->setText(tr("Browse…"));
    connect(browseIn, &QToolButton::clicked, this, &CompensateDialog::browseInput);
    connect(browseOut, &QToolButton::clicked, this, &CompensateDialog::browseOutput);
    // A typed tool path gets the default program beside it, unless one was chosen.
    connect(m_input, &QLineEdit::editingFinished, this, [this]() { suggestOutput(); });
    auto* inRow = new QHBoxLayout;
    inRow->addWidget(m_input);
    inRow->addWidget(browseIn);
    auto* outRow = new QHBoxLayout;
    outRow->addWidget(m_output);
    outRow->addWidget(browseOut);

    // Work-piece frame and tolerances
    const solver::WorkpieceFrame remembered = rememberedFrame(m_source.profileName);
    auto* frameGrid = new QGridLayout;
    const QString frameNames[] = {u"x"_s, u"y"_s, u"z"_s, u"a"_s, u"b"_s, u"c"_s};
    for (int i = 0; i < 6; ++i) {
        auto* box = new QDoubleSpinBox(this);
        box->setObjectName(u"frame_"_s + frameNames[i]);
        box->setDecimals(i < 3 ? 3 : 4);
        box->setRange(i < 3 ? -5000 : -360, i < 3 ? 5000 : 360);
        box->setSuffix(i < 3 ? u" mm"_s : u"°"_s);
        box->setValue(i < 3 ? remembered.origin[i] : remembered.rotationDeg[i - 3]);
        m_frame[std::size_t(i)] = box;
        frameGrid->addWidget(new QLabel(frameNames[i] + u':', this), i / 3, 2 * (i % 3));
        frameGrid->addWidget(box, i / 3, 2 * (i % 3) + 1);
    }
    const solver::ToolPathCompensationOptions defaults;
    m_tolerance = new QDoubleSpinBox(this);
    m_tolerance->setObjectName(u"toleranceUm"_s);
    m_tolerance->setRange(0.01, 1000);
    m_tolerance->setDecimals(2);
    m_tolerance->setSuffix(u" µm"_s);
    m_tolerance->setValue(settings.value(u"compensate/toleranceUm"_s, defaults.toleranceUm).toDouble());
    m_angleTolerance = new QDoubleSpinBox(this);
    m_angleTolerance->setObjectName(u"angleToleranceArcsec"_s);
    m_angleTolerance->setRange(0.1, 36000);
    m_angleTolerance->setDecimals(1);
    m_angleTolerance->setSuffix(u"″"_s);
    m_angleTolerance->setValue(settings.value(u"compensate/angleToleranceArcsec"_s, defaults.angleToleranceArcsec).toDouble());
    auto* tolRow = new QHBoxLayout;
    tolRow->addWidget(new QLabel(tr("tool tip"), this));
    tolRow->addWidget(m_tolerance);
    tolRow->addWidget(new QLabel(tr("tool axis"), this));
    tolRow->addWidget(m_angleTolerance);
    tolRow->addStretch();

    auto* form = new QFormLayout;
    auto* inLabel = new QLabel(tr("&Tool path:"), this);
    inLabel->setBuddy(m_input);
    auto* outLabel = new QLabel(tr("&Output program:"), this);
    outLabel->setBuddy(m_output);
    form->addRow(inLabel, inRow);
    form->addRow(outLabel, outRow);
    form->addRow(tr("Work-piece frame:"), frameGrid);
    form->addRow(tr("Tolerances:"), tolRow);
    auto* what = new QLabel(this);
    what->setWordWrap(true);
    what->setText(m_source.truth ? tr("Model: %1 of profile “%2”, identified on the virtual prototype: the deviation is predicted on it.")
                                       .arg(m_source.calibrationLabel, m_source.profileName)
                                 : tr("Model: %1 of profile “%2”: the correction against the nominal program is shown.")
                                       .arg(m_source.calibrationLabel, m_source.profileName));
    form->addRow(what);

    // Run, progress
    m_run = new QPushButton(tr("&Compensate"), this);
    m_run->setObjectName(u"compensateRun"_s);
    m_run->setDefault(true);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(u"compensateCancel"_s);
    m_cancel->setEnabled(false);
    m_close = new QPushButton(tr("Close"), this);
    m_progress = new QProgressBar(this);
    m_progress->setRange(0, 1000);
    m_progress->setValue(0);
    m_progress->setTextVisible(false);
    m_status = new QLabel(this);
    m_status->setObjectName(u"compensateStatus"_s);
    m_status->setWordWrap(true);
    connect(m_run, &QPushButton::clicked, this, &CompensateDialog::start);
    connect(m_cancel, &QPushButton::clicked, this, &CompensateDialog::cancel);
    connect(m_close, &QPushButton::clicked, this, &CompensateDialog::reject);
    auto* runRow = new QHBoxLayout;
    runRow->addWidget(m_run);
    runRow->addWidget(m_cancel);
    runRow->addWidget(m_progress, 1);
    runRow->addWidget(m_close);

    // Result
    m_xy = makePlot(tr("Path, XY projection"), tr("x (mm)"), tr("y (mm)"), u"compensateXY"_s);
    m_xz = makePlot(tr("Path, XZ projection"), tr("x (mm)"), tr("z (mm)"), u"compensateXZ"_s);
    m_deviation = makePlot(tr("Predicted deviation along the path"), tr("path length (mm)"), tr("deviation (µm)"), u"compensateDeviation"_s);
    m_deviation->legend->setVisible(true);
    m_deviation->legend->setFont(QFont(font().family(), 8));
    m_deviation->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    m_figures = new QLabel(this);
    m_figures->setObjectName(u"compensateFigures"_s);
    m_figures->setWordWrap(true);
    m_figures->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_figures->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    auto* projections = new QSplitter(Qt::Vertical);
    projections->addWidget(m_xy);
    projections->addWidget(m_xz);
    auto* right = new QSplitter(Qt::Vertical);
    right->addWidget(m_deviation);
    right->addWidget(m_figures);
    auto* results = new QSplitter(Qt::Horizontal);
    results->addWidget(projections);
    results->addWidget(right);
    results->setStretchFactor(0, 2);
    results->setStretchFactor(1, 3);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(runRow);
    layout->addWidget(m_status);
    layout->addWidget(results, 1);
    resize(1000, 680);
    clearResult();
}

CompensateDialog::~CompensateDialog() = default; // a running job is canceled when it is deleted with the dialog

QWidget* CompensateDialog::xyPlot() const { return m_xy; }
QWidget* CompensateDialog::xzPlot() const { return m_xz; }
QWidget* CompensateDialog::deviationPlot() const { return m_deviation; }

solver::WorkpieceFrame CompensateDialog::frame() const
{
    solver::WorkpieceFrame f;
    for (int i = 0; i < 3; ++i) {
        f.origin[i] = m_frame[std::size_t(i)]->value();
        f.rotationDeg[i] = m_frame[std::size_t(i + 3)]->value();
    }
    return f;
}

solver::WorkpieceFrame CompensateDialog::rememberedFrame(const QString& profileName)
{
    solver::WorkpieceFrame f;
    const QStringList values = QSettings().value(frameKey(profileName)).toStringList();
    if (values.size() != 6)
        return f;
    for (int i = 0; i < 6; ++i) {
        bool ok = false;
        const double v = values[i].toDouble(&ok);
        if (!ok || !std::isfinite(v))
            return {};
        (i < 3 ? f.origin[i] : f.rotationDeg[i - 3]) = v;
    }
    return f;
}

QString CompensateDialog::defaultFolder() const
{
    const QString last = QSettings().value(u"compensate/folder"_s).toString();
    if (!last.isEmpty() && QFileInfo(last).isDir())
        return last;
    return QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
}

void CompensateDialog::browseInput()
{
    const QString start = m_input->text().isEmpty() ? defaultFolder() : QFileInfo(m_input->text()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Tool path to compensate"), start,
                                                      tr("Tool paths (*.csv *.nc *.ngc *.gcode *.tap *.apt *.cls *.cl);;All files (*)"));
    if (path.isEmpty())
        return;
    m_input->setText(path);
    suggestOutput();
}

void CompensateDialog::suggestOutput()
{
    // Only over an empty field or the previous suggestion: a program the user chose is kept.
    const QString path = m_input->text().trimmed();
    const QString current = m_output->text().trimmed();
    if (path.isEmpty() || (!current.isEmpty() && current != m_suggestedOutput))
        return;
    const QFileInfo in(path);
    m_suggestedOutput = QDir(in.absolutePath()).filePath(in.completeBaseName() + u"-compensated.nc"_s);
    m_output->setText(m_suggestedOutput);
}

void CompensateDialog::browseOutput()
{
    const QString start = m_output->text().isEmpty() ? defaultFolder() : m_output->text();
    const QString path = QFileDialog::getSaveFileName(this, tr("Compensated axis program"), start, tr("Axis programs (*.nc);;All files (*)"));
    if (path.isEmpty())
        return;
    m_output->setText(path);
}

void CompensateDialog::setRunning(bool running)
{
    m_run->setEnabled(!running);
    m_cancel->setEnabled(running);
    m_input->setEnabled(!running);
    m_output->setEnabled(!running);
    for (auto* box : m_frame)
        box->setEnabled(!running);
    m_tolerance->setEnabled(!running);
    m_angleTolerance->setEnabled(!running);
}

void CompensateDialog::fail(const QString& message)
{
    m_status->setText(message);
    setRunning(false);
    emit runFinished(false);
}

void CompensateDialog::start()
{
    if (isRunning())
        return;
    const QString input = m_input->text().trimmed();
    const QString output = m_output->text().trimmed();
    if (input.isEmpty() || !QFileInfo(input).isFile()) {
        m_status->setText(tr("Choose the tool path to compensate (an existing file)."));
        return;
    }
    if (output.isEmpty()) {
        m_status->setText(tr("Choose the axis program to write."));
        return;
    }
    if (QFileInfo(output).absoluteFilePath() == QFileInfo(input).absoluteFilePath()) {
        m_status->setText(tr("The program cannot replace the tool path it is computed from."));
        return;
    }
    core::CompensateParams params;
    params.input = input;
    params.output = output;
    params.machine = m_source.model;
    params.modelLabel = m_source.calibrationLabel;
    params.profileLabel = m_source.profileName;
    params.options.frame = frame();
    params.options.toleranceUm = m_tolerance->value();
    params.options.angleToleranceArcsec = m_angleTolerance->value();
    params.options.threads = std::max(1, QThread::idealThreadCount());
    if (const std::string problem = params.options.validate(); !problem.empty()) {
        m_status->setText(QString::fromStdString(problem));
        return;
    }

    // Remembered when it is used: the frame per profile, tolerances and the folder for all.
    QSettings settings;
    const auto f = params.options.frame;
    settings.setValue(frameKey(m_source.profileName),
                      QStringList{QString::number(f.origin.x(), 'g', 15), QString::number(f.origin.y(), 'g', 15), QString::number(f.origin.z(), 'g', 15),
                                  QString::number(f.rotationDeg.x(), 'g', 15), QString::number(f.rotationDeg.y(), 'g', 15),
                                  QString::number(f.rotationDeg.z(), 'g', 15)});
    settings.setValue(u"compensate/toleranceUm"_s, params.options.toleranceUm);
    settings.setValue(u"compensate/angleToleranceArcsec"_s, params.options.angleToleranceArcsec);
    settings.setValue(u"compensate/folder"_s, QFileInfo(input).absolutePath());

    clearResult();
    m_runInput = input;
    m_runFrame = params.options.frame;
    setRunning(true);
    m_progress->setValue(0);
    m_status->setText(tr("Compensating %1…").arg(QFileInfo(input).fileName()));
    m_job = core::makeCompensateJob(std::move(params), this);
    connect(m_job, &core::JobBase::progressChanged, this, [this]() {
        if (m_job)
            m_progress->setValue(m_job->progress().done / 2); // the evaluation is the second half
    });
    connect(m_job, &core::JobBase::succeeded, this, [this]() {
        m_result = *m_job->result();
        startPreview();
    });
    connect(m_job, &core::JobBase::failed, this, [this](const QString& message) { fail(tr("Not compensated: %1").arg(message)); });
    connect(m_job, &core::JobBase::canceled, this, [this]() { fail(tr("Canceled: no program was written.")); });
    connect(m_job, &core::JobBase::finished, this, [this]() {
        if (m_job)
            m_job->deleteLater();
        m_job = nullptr;
    });
    m_job->start();
}

void CompensateDialog::startPreview()
{
    m_status->setText(tr("Written %1; evaluating the path…").arg(QDir::toNativeSeparators(m_output->text().trimmed())));
    CompensationPreviewParams params;
    params.input = m_runInput;
    params.model = m_source.model;
    params.truth = m_source.truth;
    params.frame = m_runFrame;
    m_previewJob = makeCompensationPreviewJob(std::move(params), this);
    connect(m_previewJob, &core::JobBase::progressChanged, this, [this]() {
        if (m_previewJob)
            m_progress->setValue(500 + m_previewJob->progress().done / 2);
    });
    connect(m_previewJob, &core::JobBase::succeeded, this, [this]() {
        m_preview = *m_previewJob->result();
        m_progress->setValue(1000);
        setRunning(false);
        showResult();
        emit runFinished(true);
    });
    connect(m_previewJob, &core::JobBase::failed, this, [this](const QString& message) {
        fail(tr("The program was written, but the path could not be evaluated: %1").arg(message));
    });
    connect(m_previewJob, &core::JobBase::canceled, this,
            [this]() { fail(tr("The program was written; its evaluation was canceled.")); });
    connect(m_previewJob, &core::JobBase::finished, this, [this]() {
        if (m_previewJob)
            m_previewJob->deleteLater();
        m_previewJob = nullptr;
    });
    m_previewJob->start();
}

void CompensateDialog::cancel()
{
    if (m_job)
        m_job->cancel();
    if (m_previewJob)
        m_previewJob->cancel();
}

void CompensateDialog::reject()
{
    cancel();
    QDialog::reject();
}

void CompensateDialog::clearResult()
{
    m_result.reset();
    m_preview.reset();
    for (QCustomPlot* plot : {m_xy, m_xz, m_deviation}) {
        plot->clearPlottables();
        plot->replot();
    }
    m_figures->setText(tr("The result appears here once the program is compensated."));
}

void CompensateDialog::showResult()
{
    if (!m_result || !m_preview)
        return;
    const auto& s = m_result->summary;
    const auto& p = *m_preview;

    // Projections of the intended path (frame A)
    QVector<double> x, y, z, t;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, zmin = 1e300, zmax = -1e300;
    for (std::size_t i = 0; i < p.tips.size(); ++i) {
        const auto& q = p.tips[i];
        t << double(i);
        x << q.x();
        y << q.y();
        z << q.z();
        xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
        ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
        zmin = std::min(zmin, q.z()), zmax = std::max(zmax, q.z());
    }
    for (auto [plot, v, lo, hi] : {std::tuple{m_xy, &y, ymin, ymax}, std::tuple{m_xz, &z, zmin, zmax}}) {
        auto* curve = new QCPCurve(plot->xAxis, plot->yAxis);
        curve->setPen(QPen(kPath, 1.2));
        curve->setData(t, x, *v, true);
        plot->replot(); // lays the axis rect out before the equal scales are set
        fitEqual(plot, xmin, xmax, lo, hi);
        plot->replot();
    }

    // Deviation along the path
    QVector<double> length, before, after;
    double along = 0;
    for (std::size_t i = 0; i < p.tips.size(); ++i) {
        if (i > 0)
            along += (p.tips[i] - p.tips[i - 1]).norm();
        length << along;
        before << p.beforeUm[i];
        if (p.onPrototype)
            after << p.afterUm[i];
    }
    auto* g1 = m_deviation->addGraph();
    g1->setPen(QPen(kBefore, 1.4));
    g1->setName(p.onPrototype ? tr("before compensation (nominal program)") : tr("correction: nominal program on the model"));
    g1->setData(length, before, true);
    double top = p.maxBeforeUm;
    if (p.onPrototype) {
        auto* g2 = m_deviation->addGraph();
        g2->setPen(QPen(kAfter, 1.4));
        g2->setName(tr("after compensation"));
        g2->setData(length, after, true);
        top = std::max(top, p.maxAfterUm);
    }
    m_deviation->xAxis->setRange(0, std::max(along, 1.0));
    m_deviation->yAxis->setRange(0, std::max(top * 1.4, 0.01)); // headroom for the legend
    m_deviation->replot();

    // Figures
    const auto& geo = m_source.model.geometry;
    const QString axisNames[] = {u"d1"_s, u"d2"_s, u"d3"_s};
    QString limits;
    for (int a = 0; a < 3; ++a)
        limits += tr("%1 %2 … %3 mm (stroke %4 … %5 mm)<br>")
                      .arg(axisNames[a])
                      .arg(p.axisMin[std::size_t(a)], 0, 'f', 2)
                      .arg(p.axisMax[std::size_t(a)], 0, 'f', 2)
                      .arg(geo.actuatorMin(), 0, 'f', 0)
                      .arg(geo.actuatorMax(), 0, 'f', 0);
    limits += tr("θ4 %1° … %2° (unlimited)<br>θ5 %3° … %4° (wrist limit ±%5°)")
                  .arg(p.axisMin[3], 0, 'f', 2)
                  .arg(p.axisMax[3], 0, 'f', 2)
                  .arg(p.axisMin[4], 0, 'f', 2)
                  .arg(p.axisMax[4], 0, 'f', 2)
                  .arg(geo.wristLimitDeg, 0, 'f', 0);
    QString deviation;
    if (p.onPrototype)
        deviation = tr("<b>On the virtual prototype</b>, at the input points: before %1 max (%2 RMS), after %3 max (%4 RMS); "
                       "after the best rigid alignment of the set-up: before %5, after %6.")
                        .arg(um(p.maxBeforeUm), um(p.rmsBeforeUm), um(p.maxAfterUm), um(p.rmsAfterUm), um(p.alignedBeforeUm),
                             um(p.alignedAfterUm));
    else
        deviation = tr("<b>Correction</b> of the calibration along the path (the nominal program on the calibrated model): %1 max (%2 RMS); "
                       "%3 after the best rigid alignment of the set-up.")
                        .arg(um(p.maxBeforeUm), um(p.rmsBeforeUm), um(p.alignedBeforeUm));
    const QString sampled = p.stride > 1 ? tr(" (%1 of them shown, evenly spaced)").arg(p.tips.size()) : QString();
    m_figures->setText(
        tr("<b>%1</b> (%2): %3 input items, %4 points%5 → %6 blocks, %7 motion blocks, %8 inserted.<br>"
           "On the model: largest chord deviation %9, largest angle deviation %10″ (tolerances %11, %12″). "
           "Run time %13 s at the programmed feeds; computed in %14 s.<br>%15%16<br>%17")
            .arg(QFileInfo(m_runInput).fileName().toHtmlEscaped(), core::toolPathFormatName(m_result->format))
            .arg(s.inputItems)
            .arg(s.inputPoints)
            .arg(sampled)
            .arg(s.outputBlocks)
            .arg(s.motionBlocks)
            .arg(s.insertedBlocks)
            .arg(um(s.maxChordDeviationUm))
            .arg(s.maxAngleDeviationArcsec, 0, 'f', 2)
            .arg(um(m_tolerance->value()))
            .arg(m_angleTolerance->value(), 0, 'f', 1)
            .arg(s.runSeconds, 0, 'f', 1)
            .arg(m_result->seconds, 0, 'f', 2)
            .arg(deviation)
            .arg(p.skipped > 0 ? tr(" %1 points could not be evaluated.").arg(p.skipped) : QString())
            .arg(limits));
    m_status->setText(tr("Written %1.").arg(QDir::toNativeSeparators(m_output->text().trimmed())));
}

} // namespace hc::ui
