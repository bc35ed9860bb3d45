#include "core/MachineRun.h"

#include "core/Tr.h"
#include "model/Units.h"
#include "storage/AtomicFile.h"
#include "storage/AxisProgramFile.h"

#include <QFileInfo>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

namespace {

/// printf's %.<precision>g in the C locale whatever the process's (Qt sets LC_NUMERIC from the
/// environment: snprintf would write "0,5" under a German locale, and the readers refuse it).
std::string gText(double v, int precision)
{
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, precision);
    return std::string(buffer, r.ptr);
}

/// printf's %.12g (what the command line writes with fmt's {:.12g}).
std::string g12(double v)
{
    return gText(v, 12);
}

} // namespace

QByteArray formatPoseSheet(const solver::MeasurementProgram& program, const Eigen::Vector3d& centre, double barLengthMm)
{
    const auto number = [](double v) { return QByteArray::fromStdString(g12(v)); };
    // A program on several bars gives each pose's bar in a last column `bar_mm`.
    const bool severalBars = std::any_of(program.poses.begin(), program.poses.end(), [&](const solver::ProgramPose& p) {
        return p.barMm > 0 && p.barMm != program.poses.front().barMm;
    });
    QByteArray text = "# hybridcal pose sheet\n# centre_mm: " + number(centre.x()) + ',' + number(centre.y()) + ',' + number(centre.z())
                      + "\n# ballbar_nominal_mm: " + number(severalBars ? program.poses.front().barMm : barLengthMm)
                      + "\npose,x_mm,y_mm,z_mm,wx,wy,wz,theta1_deg,theta2_deg,t3_mm,theta4_deg,theta5_deg,d1_mm,d2_mm,d3_mm"
                      + (severalBars ? ",bar_mm\n" : "\n");
    int k = 0;
    for (const solver::ProgramPose& p : program.poses) {
        const Eigen::Matrix<double, 5, 1> degrees = model::readingsToDegrees(p.readings);
        QByteArrayList cells{QByteArray::number(++k)};
        for (int i = 0; i < 3; ++i)
            cells << number(p.pose.q[i]);
        for (int i = 0; i < 3; ++i)
            cells << number(p.pose.w[i]);
        for (int i = 0; i < 5; ++i)
            cells << number(degrees[i]);
        for (int i = 0; i < 3; ++i)
            cells << number(p.axes[i]);
        if (severalBars)
            cells << number(p.barMm);
        text += cells.join(',') + '\n';
    }
    return text;
}

std::vector<std::pair<std::string, std::string>> measurementProgramMetadata(const QString& profileName, const QString& planName,
                                                                           std::size_t poses, const Eigen::Vector3d& centre,
                                                                           double barLengthMm, double rangeMm, double tiltLimitDeg,
                                                                           const storage::ProgramSettings& settings)
{
    const auto number = [](double v) { return g12(v); };
    return {
        {"profile", profileName.toStdString()},
        {"plan", planName.toStdString()},
        {"poses", std::to_string(poses)},
        {"centre_mm", number(centre.x()) + "," + number(centre.y()) + "," + number(centre.z())},
        {"ballbar_nominal_mm", number(barLengthMm)},
        {"range_mm", number(rangeMm)},
        {"tilt_limit_deg", number(tiltLimitDeg)},
        {"feed_mm_per_min", number(settings.feedMmPerMin)},
        {"dwell_s", number(settings.dwellSeconds)},
        {"capture_code", settings.captureCode.toStdString()},
        {"axis_letters", settings.axisLetters.toStdString()},
    };
}

double programFirstBarMm(const solver::MeasurementPlan& plan, double radiusMm)
{
    return plan.barLengths.empty() ? radiusMm : *std::min_element(plan.barLengths.begin(), plan.barLengths.end());
}

storage::AxisProgramHeader measurementProgramHeader(const QString& profileName, const QString& planName,
                                                    const solver::MeasurementPlan& plan, std::size_t poses,
                                                    const Eigen::Vector3d& centre, double radiusMm, double rangeMm,
                                                    double tiltLimitDeg, const storage::ProgramSettings& settings,
                                                    std::optional<double> predictedP95Um)
{
    storage::AxisProgramHeader header;
    header.kind = "measurement";
    header.metadata = measurementProgramMetadata(profileName, planName, poses, centre, programFirstBarMm(plan, radiusMm), rangeMm,
                                                 tiltLimitDeg, settings);
    if (plan.bars && plan.bars->multiBar) {
        std::vector<double> used(plan.barLengths);
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
        std::string list;
        for (const double b : used)
            list += (list.empty() ? "" : ",") + gText(b, 6);
        header.metadata.emplace_back("bars_mm", list);
    }
    if (predictedP95Um)
        header.metadata.emplace_back("predicted_G_after_p95_um", gText(*predictedP95Um, 3));
    return header;
}

namespace {

Result<ProgramExportResult> exportProgram(const ProgramExportParams& p, JobContext<JobProgress>& context)
{
    if (p.plan.poses.empty())
        return std::unexpected(Tr::tr("there is no plan to export"));
    if (const QString why = p.settings.problem(); !why.isEmpty())
        return std::unexpected(Tr::tr("the profile's program settings are not usable: %1").arg(why));
    const int steps = !p.predictedP95Um && p.predictWhenMissing ? 3 : 2;
    context.report({0, steps, Tr::tr("building the program")});
    solver::ProgramOptions options;
    options.dwellSeconds = p.settings.dwellSeconds;
    options.feedMmPerMin = p.settings.feedMmPerMin;
    options.captureCode = p.settings.captureCode.toStdString();
    options.rangeMm = p.rangeMm;
    if (const std::string why = options.validate(); !why.empty())
        return std::unexpected(QString::fromStdString(why));
    // A plan on several bars starts on its shortest (as `hybridcal program` builds it).
    const double firstBar = programFirstBarMm(p.plan, p.barLengthMm);
    const auto program = solver::buildMeasurementProgram(p.geometry, p.plan, p.centre, firstBar, options);
    if (!program)
        return std::unexpected(Tr::tr("the program cannot be built: %1").arg(QString::fromStdString(program.error().message)));
    if (context.isCanceled())
        return std::unexpected(Tr::tr("cancelled; nothing was written"));
    // The header's prediction: the plan page's, or (the export came before it finished) the
    // same prediction made here, as `hybridcal program` makes it.
    std::optional<double> predicted = p.predictedP95Um;
    if (!predicted && p.predictWhenMissing) {
        context.report({1, steps, Tr::tr("predicting the accuracy after calibration")});
        const auto g = solver::predictAccuracy(p.geometry, p.plan.readings, p.predictionCentre, *p.predictWhenMissing);
        if (!g)
            return std::unexpected(Tr::tr("the prediction failed: %1").arg(QString::fromStdString(g.error().message)));
        predicted = g->gP95Um;
        if (context.isCanceled())
            return std::unexpected(Tr::tr("cancelled; nothing was written"));
    }
    context.report({steps - 1, steps, Tr::tr("writing %1").arg(QFileInfo(p.programPath).fileName())});
    const storage::AxisProgramHeader header = measurementProgramHeader(p.profileName, p.planName, p.plan, program->poses.size(), p.centre,
                                                                       p.barLengthMm, p.rangeMm, p.tiltLimitDeg, p.settings, predicted);
    QList<QPair<QString, QByteArray>> files{{p.programPath, storage::formatAxisProgram(header, program->blocks, p.settings.letters())}};
    if (!p.posesPath.isEmpty()) {
        if (QFileInfo(p.posesPath).absoluteFilePath() == QFileInfo(p.programPath).absoluteFilePath())
            return std::unexpected(Tr::tr("the program and the pose sheet name the same file"));
        files.append({p.posesPath, formatPoseSheet(*program, p.centre, firstBar)});
    }
    if (const auto written = storage::writeFilesAtomically(files); !written)
        return std::unexpected(written.error().toString());
    ProgramExportResult result;
    result.programPath = p.programPath;
    result.posesPath = p.posesPath;
    result.poses = static_cast<int>(program->poses.size());
    result.motionBlocks = program->motionBlocks;
    result.runSeconds = program->runSeconds;
    result.pathMm = program->pathMm;
    result.barChanges = program->barChanges;
    result.predictedP95Um = predicted;
    result.predictedHere = predicted && !p.predictedP95Um;
    for (const solver::ProgramPose& pose : program->poses)
        if (result.barsMm.isEmpty() || result.barsMm.back() != pose.barMm)
            result.barsMm.append(pose.barMm);
    return result;
}

Result<RecordingLoadResult> loadRecordings(RecordingAssemblyParams params, JobContext<JobProgress>& context)
{
    RecordingLoadResult result;
    result.machineLogName = QFileInfo(params.machineLog).fileName();
    QStringList ballbarNames{QFileInfo(params.ballbarLog).fileName()};
    for (const QString& later : params.laterBallbarLogs)
        ballbarNames << QFileInfo(later).fileName();
    result.ballbarLogName = ballbarNames.join(u" + "_s);
    params.onMachineSample = [&result](const model::MachineSample& s) {
        for (std::size_t k = 0; k < s.readings.size(); ++k)
            result.machine[k].add(s.time, s.readings[k]);
    };
    params.onBallbarSample = [&result](const model::BallbarSample& b) { result.ballbar.add(b.time, b.deviationUm); };
    const QString text = Tr::tr("reading %1 and %2").arg(result.machineLogName, result.ballbarLogName);
    context.report({0, 1000, text});
    auto outcome = assembleRecordings(
        params, [&](double f) { context.report({static_cast<int>(std::lround(f * 1000)), 1000, text}); }, context.cancelFlag());
    if (context.isCanceled())
        return std::unexpected(Tr::tr("cancelled; nothing was assembled"));
    if (!outcome)
        return std::unexpected(outcome.error().message);
    result.outcome = std::move(*outcome);
    result.ballbar.shift(-result.outcome.result.clockOffsetSeconds);

    // Every dwell with what became of it: the assembly keeps the measurements in dwell order and
    // names the left-out ones by their times.
    const solver::AssemblyResult& a = result.outcome.result;
    std::size_t leftOut = 0, measurement = 0;
    for (const solver::Dwell& d : result.outcome.dwells) {
        DwellView v;
        v.dwell = d;
        if (leftOut < a.leftOut.size() && a.leftOut[leftOut].start == d.start && a.leftOut[leftOut].end == d.end) {
            v.leftOutReason = QString::fromStdString(a.leftOut[leftOut].reason);
            v.pose = a.leftOut[leftOut].pose;
            ++leftOut;
        } else if (measurement < a.session.measurements.size()) {
            v.measurement = static_cast<int>(measurement);
            v.pose = a.measurementPoses[measurement];
            ++measurement;
        }
        result.dwells.push_back(v);
    }
    if (leftOut != a.leftOut.size() || measurement != a.session.measurements.size())
        return std::unexpected(Tr::tr("the dwells and the assembled measurements do not correspond"));
    context.report({1000, 1000, text});
    return result;
}

} // namespace

ProgramExportJob* makeProgramExportJob(ProgramExportParams params, QObject* parent)
{
    auto* job = new ProgramExportJob([params = std::move(params)](JobContext<JobProgress>& context) { return exportProgram(params, context); },
                                     JobBase::CancelPolicy::KeepCommitted, parent);
    job->setObjectName(u"programExportJob"_s);
    return job;
}

RecordingLoadJob* makeRecordingLoadJob(RecordingAssemblyParams params, QObject* parent)
{
    auto* job = new RecordingLoadJob([params = std::move(params)](JobContext<JobProgress>& context) { return loadRecordings(params, context); },
                                     parent);
    job->setObjectName(u"recordingLoadJob"_s);
    return job;
}

StreamEnvelope::StreamEnvelope(int bins, double initialWidthSeconds)
    : m_min(static_cast<std::size_t>(std::max(bins, 2) & ~1), std::numeric_limits<double>::infinity()),
      m_max(m_min.size(), -std::numeric_limits<double>::infinity()), m_width(initialWidthSeconds)
{
}

void StreamEnvelope::add(double time, double value)
{
    if (!std::isfinite(time) || !std::isfinite(value))
        return;
    if (m_count == 0)
        m_start = time;
    ++m_count;
    const double n = static_cast<double>(m_min.size());
    double index = std::floor((time - m_start) / m_width);
    if (index < 0)
        index = 0; // the streams are in time order; a reading at the very start stays in bin 0
    while (index >= n) {
        // Merge pairs: bin i takes bins 2i and 2i + 1.
        const std::size_t half = m_min.size() / 2;
        for (std::size_t i = 0; i < half; ++i) {
            m_min[i] = std::min(m_min[2 * i], m_min[2 * i + 1]);
            m_max[i] = std::max(m_max[2 * i], m_max[2 * i + 1]);
        }
        std::fill(m_min.begin() + static_cast<std::ptrdiff_t>(half), m_min.end(), std::numeric_limits<double>::infinity());
        std::fill(m_max.begin() + static_cast<std::ptrdiff_t>(half), m_max.end(), -std::numeric_limits<double>::infinity());
        m_used = (m_used + 1) / 2;
        m_width *= 2;
        index = std::floor((time - m_start) / m_width);
    }
    const auto i = static_cast<std::size_t>(index);
    m_min[i] = std::min(m_min[i], value);
    m_max[i] = std::max(m_max[i], value);
    m_used = std::max(m_used, static_cast<int>(i) + 1);
}

} // namespace hc::core
