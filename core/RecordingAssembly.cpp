#include "core/RecordingAssembly.h"

#include "solver/RecordingSimulation.h"
#include "storage/AxisProgramFile.h"
#include "storage/CsvReader.h"
#include "storage/RecordingFiles.h"

#include <QFileInfo>

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

namespace {

RecordingAssemblyError fileError(const storage::FileError& e) { return {e.toString(), true}; }

} // namespace

std::expected<std::vector<solver::PlannedPose>, storage::FileError> readPlannedPosesFromProgram(const QString& path)
{
    std::vector<solver::PlannedPose> poses;
    std::optional<model::AxisValues> last;
    const auto info = storage::readAxisProgram(path, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        if (b.kind == model::AxisBlock::Kind::Rapid || b.kind == model::AxisBlock::Kind::Feed)
            last = b.axes;
        else if (b.kind == model::AxisBlock::Kind::Code) {
            const int k = solver::captureCommentPose(b.comment);
            if (k > 0) {
                if (!last)
                    return std::unexpected(storage::FileError{path, b.line, 0, u"capture of pose %1 before any motion block"_s.arg(k)});
                poses.push_back({k, *last});
            }
        }
        return {};
    });
    if (!info)
        return std::unexpected(info.error());
    if (poses.empty())
        return std::unexpected(storage::FileError{path, 0, 0, u"the program has no capture block with a '(pose k)' comment"_s});
    return poses;
}

std::expected<std::vector<solver::PlannedPose>, storage::FileError> readPlannedPosesFromSheet(const QString& path)
{
    static const std::vector<std::string_view> columns{"pose", "x_mm", "y_mm", "z_mm", "wx", "wy", "wz", "theta1_deg",
                                                       "theta2_deg", "t3_mm", "theta4_deg", "theta5_deg", "d1_mm", "d2_mm", "d3_mm"};
    const auto csv = storage::readCsvFile(path, columns, {16 * 1024 * 1024, 100'000});
    if (!csv)
        return std::unexpected(csv.error());
    std::vector<solver::PlannedPose> poses;
    for (const auto& row : csv->rows) {
        std::array<double, 15> v{};
        for (std::size_t k = 0; k < columns.size(); ++k) {
            const auto n = csv->number(row, k, columns[k]);
            if (!n)
                return std::unexpected(n.error());
            v[k] = *n;
        }
        if (v[0] < 1 || v[0] > 1e9 || std::floor(v[0]) != v[0])
            return std::unexpected(csv->errorAt(row, 0, u"column 'pose': a pose number is a positive whole number"_s));
        solver::PlannedPose p;
        p.number = static_cast<int>(v[0]);
        p.axes << v[12], v[13], v[14], v[10], v[11];
        poses.push_back(p);
    }
    return poses;
}

std::expected<RecordingAssemblyOutcome, RecordingAssemblyError> assembleRecordings(const RecordingAssemblyParams& params,
                                                                                  const std::function<void(double)>& progress,
                                                                                  const std::atomic_bool* cancel)
{
    if (const std::string problem = params.options.validate(); !problem.empty())
        return std::unexpected(RecordingAssemblyError{QString::fromStdString(problem), true});
    if (!params.centre.allFinite())
        return std::unexpected(RecordingAssemblyError{u"the centre must be three finite numbers"_s, true});
    const auto cancelled = [&] { return cancel && cancel->load(); };
    const RecordingAssemblyError cancelError{u"cancelled"_s, false};

    std::optional<std::vector<solver::PlannedPose>> planned;
    if (!params.program.isEmpty() && !params.poses.isEmpty())
        return std::unexpected(RecordingAssemblyError{u"give the program or the pose sheet, not both"_s, true});
    if (!params.program.isEmpty()) {
        auto p = readPlannedPosesFromProgram(params.program);
        if (!p)
            return std::unexpected(fileError(p.error()));
        planned = std::move(*p);
    } else if (!params.poses.isEmpty()) {
        auto p = readPlannedPosesFromSheet(params.poses);
        if (!p)
            return std::unexpected(fileError(p.error()));
        planned = std::move(*p);
    }

    // Both headers first: a refused ball-bar log is named before the long machine pass.
    storage::BallbarLogReader ballbarHeader(params.ballbarLog);
    if (const auto opened = ballbarHeader.open(); !opened)
        return std::unexpected(fileError(opened.error()));
    const double calibrated = ballbarHeader.calibratedLengthMm();
    storage::MachineLogReader machine(params.machineLog);
    if (const auto opened = machine.open(); !opened)
        return std::unexpected(fileError(opened.error()));

    // Progress: the machine log, then one or two passes over the ball-bar log, by bytes.
    const bool estimate = !params.options.clockOffsetSeconds.has_value();
    const double machineBytes = std::max<double>(1, static_cast<double>(machine.size()));
    const double ballbarBytes = std::max<double>(1, static_cast<double>(ballbarHeader.size()));
    const double totalBytes = machineBytes + ballbarBytes * (estimate ? 2 : 1);
    double doneBytes = 0;
    auto report = [&](double bytes) {
        if (progress)
            progress(std::clamp((doneBytes + bytes) / totalBytes, 0.0, 1.0));
    };

    RecordingAssemblyOutcome out;
    solver::DwellFinder finder(params.options);
    model::MachineSample sample;
    for (qint64 n = 0;; ++n) {
        const auto more = machine.next(sample);
        if (!more)
            return std::unexpected(fileError(more.error()));
        if (!*more)
            break;
        finder.add(sample);
        if (params.onMachineSample)
            params.onMachineSample(sample);
        if ((n & 0xFFFF) == 0) {
            if (cancelled())
                return std::unexpected(cancelError);
            report(static_cast<double>(machine.position()));
        }
    }
    out.machineRows = machine.rows();
    out.dwells = finder.finish();
    out.peakBufferedSamples = finder.peakBufferedSamples();
    doneBytes += machineBytes;
    if (out.dwells.empty())
        return std::unexpected(RecordingAssemblyError{
            QString::fromStdString(solver::assembleSession({}, calibrated, params.centre, planned, params.options, 0).error().message), false});

    auto ballbarPass = [&](const std::function<void(const model::BallbarSample&)>& take) -> std::expected<void, RecordingAssemblyError> {
        storage::BallbarLogReader reader(params.ballbarLog);
        if (const auto opened = reader.open(); !opened)
            return std::unexpected(fileError(opened.error()));
        model::BallbarSample b;
        for (qint64 n = 0;; ++n) {
            const auto more = reader.next(b);
            if (!more)
                return std::unexpected(fileError(more.error()));
            if (!*more)
                break;
            take(b);
            if ((n & 0xFFFF) == 0) {
                if (cancelled())
                    return std::unexpected(cancelError);
                report(static_cast<double>(reader.position()));
            }
        }
        out.ballbarRows = reader.rows();
        doneBytes += ballbarBytes;
        return {};
    };

    double offset = params.options.clockOffsetSeconds.value_or(0.0);
    if (estimate) {
        solver::BallbarSteadiness steadiness(params.options);
        if (const auto pass = ballbarPass([&](const model::BallbarSample& b) { steadiness.add(b); }); !pass)
            return std::unexpected(pass.error());
        out.ballbarRuns = steadiness.finish();
        out.estimate = solver::estimateClockOffset(out.dwells, finder.firstTime(), finder.lastTime(), out.ballbarRuns,
                                                   steadiness.firstTime(), steadiness.lastTime(), params.options);
        if (!out.estimate.found)
            return std::unexpected(RecordingAssemblyError{u"the clock offset was not found: %1 (give it with --clock-offset-s)"_s.arg(
                                                              QString::fromStdString(out.estimate.message)),
                                                          false});
        offset = out.estimate.offsetSeconds;
    }
    solver::DwellBallbarAverager averager(out.dwells, offset, params.options.settleSeconds);
    if (const auto pass = ballbarPass([&](const model::BallbarSample& b) {
            averager.add(b);
            if (params.onBallbarSample)
                params.onBallbarSample(b);
        });
        !pass)
        return std::unexpected(pass.error());
    averager.finish();

    auto assembled = solver::assembleSession(out.dwells, calibrated, params.centre, planned, params.options, params.minimumMeasurements);
    if (!assembled)
        return std::unexpected(RecordingAssemblyError{QString::fromStdString(assembled.error().message), false});
    out.result = std::move(*assembled);
    out.result.clockOffsetSeconds = offset;
    out.result.clockOffsetEstimated = estimate;
    model::MeasurementSession& session = out.result.session;
    session.clockOffsetSeconds = offset;
    session.notes.emplace_back("source", "assembled from recordings");
    session.notes.emplace_back("machine_log", QFileInfo(params.machineLog).fileName().toStdString());
    session.notes.emplace_back("ballbar_log", QFileInfo(params.ballbarLog).fileName().toStdString());
    if (!params.program.isEmpty())
        session.notes.emplace_back("program", QFileInfo(params.program).fileName().toStdString());
    if (!params.poses.isEmpty())
        session.notes.emplace_back("poses", QFileInfo(params.poses).fileName().toStdString());
    if (progress)
        progress(1.0);
    return out;
}

} // namespace hc::core
