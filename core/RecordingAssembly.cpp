#include "core/RecordingAssembly.h"

#include "solver/RecordingSimulation.h"
#include "storage/AxisProgramFile.h"
#include "storage/CsvReader.h"
#include "storage/RecordingFiles.h"
#include "storage/Sha256.h"

#include <QFileInfo>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

namespace {

RecordingAssemblyError fileError(const storage::FileError& e) { return {e.toString(), true}; }

} // namespace

std::expected<std::vector<solver::PlannedPose>, storage::FileError> readPlannedPosesFromProgram(const QString& path,
                                                                                                storage::AxisProgramHeader* header)
{
    std::vector<solver::PlannedPose> poses;
    std::optional<model::AxisValues> last;
    std::optional<double> dwell; // the G04 since the last motion block
    bool stopSinceMotion = false;
    std::optional<std::size_t> captured; // the pose captured since the last motion block
    std::optional<double> bar; // the bar on, when the program names its bars
    bool namesBars = false;
    const auto info = storage::readAxisProgram(path, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        if (b.kind == model::AxisBlock::Kind::Rapid || b.kind == model::AxisBlock::Kind::Feed) {
            last = b.axes;
            dwell.reset();
            stopSinceMotion = false;
            captured.reset();
        } else if (b.kind == model::AxisBlock::Kind::Dwell)
            dwell = dwell.value_or(0.0) + b.dwellSeconds;
        else if (b.kind == model::AxisBlock::Kind::Code) {
            const bool operatorStop = b.text.starts_with("M00") || b.text.starts_with("M0 ");
            if (operatorStop) {
                if (captured)
                    poses[*captured].stopAfter = true; // it stands on into this stop
                else
                    stopSinceMotion = true;
            }
            if (operatorStop)
                if (const auto stop = solver::barStopComment(b.comment)) {
                    namesBars = true;
                    bar = stop->removal ? std::nullopt : std::optional<double>(stop->mm);
                }
            const int k = solver::captureCommentPose(b.comment);
            if (k > 0) {
                if (!last)
                    return std::unexpected(storage::FileError{path, b.line, 0, u"capture of pose %1 before any motion block"_s.arg(k)});
                if (namesBars && !bar)
                    return std::unexpected(storage::FileError{path, b.line, 0, u"capture of pose %1 with no bar attached (after "
                                                                               u"'remove the … mm bar', before the next 'change to the … mm bar')"_s.arg(k)});
                poses.push_back({.number = k, .axes = *last, .barMm = bar, .line = b.line, .dwellSeconds = dwell,
                                 .stopBefore = stopSinceMotion});
                captured = poses.size() - 1;
            }
        }
        return {};
    });
    if (!info)
        return std::unexpected(info.error());
    if (header)
        *header = info->header;
    if (poses.empty())
        return std::unexpected(storage::FileError{path, 0, 0, u"the program has no capture block with a '(pose k)' comment"_s});
    return poses;
}

std::expected<std::vector<solver::PlannedPose>, storage::FileError> readPlannedPosesFromSheet(const QString& path)
{
    static const std::vector<std::string_view> columns{"pose",       "x_mm",       "y_mm",       "z_mm",  "wx",    "wy",
                                                       "wz",         "theta1_deg", "theta2_deg", "t3_mm", "theta4_deg", "theta5_deg",
                                                       "d1_mm",      "d2_mm",      "d3_mm",      "bar_mm"};
    constexpr qint64 maxBytes = 16 * 1024 * 1024;
    const auto bytes = storage::readWholeFile(path, maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    const auto csv = storage::parseCsv(std::move(*bytes), path, columns, {maxBytes, 100'000}, 1); // bar_mm: a sheet on several bars
    if (!csv)
        return std::unexpected(csv.error());
    const bool withBars = csv->present.back();
    std::vector<solver::PlannedPose> poses;
    for (const auto& row : csv->rows) {
        std::array<double, 16> v{};
        for (std::size_t k = 0; k < (withBars ? columns.size() : columns.size() - 1); ++k) {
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
        p.line = row.line;
        if (withBars) {
            if (!(v[15] > 0))
                return std::unexpected(csv->errorAt(row, 15, u"column 'bar_mm': a bar length is positive"_s));
            p.barMm = v[15];
        }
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
    solver::AssemblyOptions options = params.options;
    if (!params.program.isEmpty() && !params.poses.isEmpty())
        return std::unexpected(RecordingAssemblyError{u"give the program or the pose sheet, not both"_s, true});
    if (!params.program.isEmpty()) {
        storage::AxisProgramHeader header;
        auto p = readPlannedPosesFromProgram(params.program, &header);
        if (!p)
            return std::unexpected(fileError(p.error()));
        planned = std::move(*p);
        if (params.rangeFromProgram)
            for (const auto& [key, value] : header.metadata)
                if (key == "range_mm") {
                    bool ok = false;
                    const double range = QString::fromStdString(value).toDouble(&ok);
                    if (!ok || !(range > 0) || !std::isfinite(range))
                        return std::unexpected(fileError(storage::FileError{
                            params.program, 0, 0, u"its header's range_mm '%1' is not a positive number of mm"_s.arg(
                                                      QString::fromStdString(value).left(40))}));
                    options.rangeMm = range;
                }
    } else if (!params.poses.isEmpty()) {
        auto p = readPlannedPosesFromSheet(params.poses);
        if (!p)
            return std::unexpected(fileError(p.error()));
        planned = std::move(*p);
    }

    // Every header first: a refused ball-bar log is named before the long machine pass.
    const QStringList logs = QStringList{params.ballbarLog} + params.laterBallbarLogs;
    const bool severalLogs = logs.size() > 1;
    std::vector<double> calibratedOf;
    double ballbarBytes = 0;
    std::vector<double> planBars; // a plan on several bars: its bars in program order
    if (planned)
        for (const solver::PlannedPose& p : *planned)
            if (p.barMm && std::find(planBars.begin(), planBars.end(), *p.barMm) == planBars.end())
                planBars.push_back(*p.barMm);
    const auto lengths = [](const std::vector<double>& v) {
        QStringList names;
        for (const double b : v)
            names << QString::number(b, 'g', 12);
        return names.join(u", ");
    };
    for (const QString& log : logs) {
        for (const QString& before : logs.mid(0, static_cast<qsizetype>(calibratedOf.size())))
            if (QFileInfo(before).absoluteFilePath() == QFileInfo(log).absoluteFilePath())
                return std::unexpected(RecordingAssemblyError{u"%1: the ball-bar log is given twice"_s.arg(log), true});
        storage::BallbarLogReader header(log);
        if (const auto opened = header.open(); !opened)
            return std::unexpected(fileError(opened.error()));
        calibratedOf.push_back(header.calibratedLengthMm());
        ballbarBytes += std::max<double>(1, static_cast<double>(header.size()));
        // A plan on several bars: each log is one of its bars.
        if (!planBars.empty()
            && std::none_of(planBars.begin(), planBars.end(),
                            [&](double b) { return std::abs(header.calibratedLengthMm() - b) <= options.rangeMm; })) {
            return std::unexpected(fileError(storage::FileError{
                log, header.calibratedLine(), 1,
                u"a ball-bar log of the %1 mm bar, which the plan does not use (its bars: %2 mm)"_s.arg(
                    QString::number(header.calibratedLengthMm(), 'g', 12), lengths(planBars))}));
        }
    }
    const double calibrated = calibratedOf.front();
    storage::MachineLogReader machine(params.machineLog);
    if (const auto opened = machine.open(); !opened)
        return std::unexpected(fileError(opened.error()));

    // Progress: the machine log, then one or two passes over the ball-bar log, by bytes.
    const bool estimate = !options.clockOffsetSeconds.has_value();
    const double machineBytes = std::max<double>(1, static_cast<double>(machine.size()));
    const double totalBytes = machineBytes + ballbarBytes * (estimate ? 2 : 1);
    double doneBytes = 0;
    auto report = [&](double bytes) {
        if (progress)
            progress(std::clamp((doneBytes + bytes) / totalBytes, 0.0, 1.0));
    };

    RecordingAssemblyOutcome out;
    solver::DwellFinder finder(options);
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
            QString::fromStdString(solver::assembleSession({}, calibrated, params.centre, planned, options, 0).error().message), false});

    // One pass over the ball-bar logs in order: `begin(k)` before log k's samples. The logs are
    // one instrument clock: each must start after the one before it ends.
    auto ballbarPass = [&](const std::function<void(int)>& begin,
                           const std::function<void(const model::BallbarSample&)>& take) -> std::expected<void, RecordingAssemblyError> {
        out.ballbarRows = 0;
        double lastTime = 0;
        int lastLine = 0;
        double passBytes = 0;
        for (qsizetype k = 0; k < logs.size(); ++k) {
            storage::BallbarLogReader reader(logs[k]);
            if (const auto opened = reader.open(); !opened)
                return std::unexpected(fileError(opened.error()));
            begin(static_cast<int>(k));
            model::BallbarSample b;
            for (qint64 n = 0;; ++n) {
                const auto more = reader.next(b);
                if (!more)
                    return std::unexpected(fileError(more.error()));
                if (!*more)
                    break;
                if (n == 0 && k > 0 && !(b.time > lastTime))
                    return std::unexpected(fileError(storage::FileError{
                        logs[k], reader.lineNumber(), 1,
                        u"its first sample (%1 s) is not after the last of %2 (%3 s, line %4): the ball-bar logs overlap in time or "
                        u"are not given in program order"_s.arg(QString::number(b.time, 'f', 3), QFileInfo(logs[k - 1]).fileName(),
                                                                QString::number(lastTime, 'f', 3))
                            .arg(lastLine)
                            + (planBars.empty() ? QString()
                                                : u" (the plan runs on the %1 mm bars in this order; these logs are of the %2 mm bars)"_s.arg(
                                                      lengths(planBars), lengths(calibratedOf)))}));
                take(b);
                lastTime = b.time;
                lastLine = reader.lineNumber();
                if ((n & 0xFFFF) == 0) {
                    if (cancelled())
                        return std::unexpected(cancelError);
                    report(passBytes + static_cast<double>(reader.position()));
                }
            }
            out.ballbarRows += reader.rows();
            passBytes += std::max<double>(1, static_cast<double>(reader.size()));
        }
        doneBytes += ballbarBytes;
        return {};
    };

    double offset = options.clockOffsetSeconds.value_or(0.0);
    if (estimate) {
        // Each log's steady stretches on their own (none spans a bar change).
        std::optional<solver::BallbarSteadiness> steadiness;
        double first = 0, last = 0;
        const auto endLog = [&] {
            if (!steadiness)
                return;
            for (solver::SteadyRun& r : steadiness->finish())
                out.ballbarRuns.push_back(std::move(r));
            if (steadiness->lastTime() > last) // an empty log ends nothing
                last = steadiness->lastTime();
        };
        bool firstLog = true;
        if (const auto pass = ballbarPass(
                [&](int) {
                    endLog();
                    steadiness.emplace(options);
                },
                [&](const model::BallbarSample& b) {
                    if (firstLog) {
                        first = b.time;
                        firstLog = false;
                    }
                    steadiness->add(b);
                });
            !pass)
            return std::unexpected(pass.error());
        endLog();
        out.estimate = solver::estimateClockOffset(out.dwells, finder.firstTime(), finder.lastTime(), out.ballbarRuns, first, last,
                                                   options);
        if (!out.estimate.found)
            return std::unexpected(RecordingAssemblyError{u"the clock offset was not found: %1 (give it with --clock-offset-s)"_s.arg(
                                                              QString::fromStdString(out.estimate.message)),
                                                          false});
        offset = out.estimate.offsetSeconds;
    }
    // A program: each matched dwell is averaged over its programmed dwell only (the capture
    // follows the G04; the last pose on a bar stands on into the M00 stop that removes it, when
    // the bar may be lifted). Without one (or a sheet), over the whole dwell (machine-io §3).
    if (planned)
        out.programmedWindows = solver::limitToProgrammedDwells(out.dwells, *planned, options);
    out.rangeMm = options.rangeMm;
    solver::DwellBallbarAverager averager(out.dwells, offset, options.settleSeconds);
    if (const auto pass = ballbarPass(
            [&](int k) {
                if (severalLogs)
                    averager.beginLog(k, calibratedOf[static_cast<std::size_t>(k)]);
            },
            [&](const model::BallbarSample& b) {
                averager.add(b);
                if (params.onBallbarSample)
                    params.onBallbarSample(b);
            });
        !pass)
        return std::unexpected(pass.error());
    averager.finish();

    auto assembled = solver::assembleSession(out.dwells, calibrated, params.centre, planned, options, params.minimumMeasurements);
    if (!assembled)
        return std::unexpected(RecordingAssemblyError{QString::fromStdString(assembled.error().message), false});
    out.result = std::move(*assembled);
    // Several bars: each measurement on its pose's bar (the plan's), else its log's; a length far
    // from its planned bar is a log given for the wrong bar, or logs in the wrong order.
    for (std::size_t k = 0; k < out.result.session.measurements.size(); ++k) {
        model::Measurement& m = out.result.session.measurements[k];
        const solver::Dwell& d = out.dwells[out.result.measurementDwells[k]];
        if (!m.barNominalMm) {
            if (severalLogs)
                m.barNominalMm = d.calibratedMm;
            continue;
        }
        if (std::abs(m.length - *m.barNominalMm) <= options.rangeMm)
            continue;
        const int pose = out.result.measurementPoses[k].value_or(0);
        int line = 0;
        for (const solver::PlannedPose& p : *planned)
            if (p.number == pose) {
                line = p.line;
                break;
            }
        const QString log = logs[d.ballbarLog];
        return std::unexpected(fileError(storage::FileError{
            params.program.isEmpty() ? params.poses : params.program, line, 0,
            u"pose %1 is planned on the %2 mm bar, but its dwell at %3 to %4 s (machine time) measured %5 mm with %6 (calibrated "
            u"%7 mm), %8 mm from the bar, beyond the range %9 mm: a ball-bar log given for the wrong bar, or the logs not in program order"_s
                .arg(pose)
                .arg(QString::number(*m.barNominalMm, 'g', 12), QString::number(d.start, 'f', 2), QString::number(d.end, 'f', 2),
                     QString::number(m.length, 'f', 4), QFileInfo(log).fileName(),
                     QString::number(calibratedOf[static_cast<std::size_t>(d.ballbarLog)], 'g', 12),
                     QString::number(std::abs(m.length - *m.barNominalMm), 'f', 3), QString::number(options.rangeMm, 'g', 6))}));
    }
    out.result.clockOffsetSeconds = offset;
    out.result.clockOffsetEstimated = estimate;
    model::MeasurementSession& session = out.result.session;
    session.clockOffsetSeconds = offset;
    session.notes.emplace_back("source", "assembled from recordings");
    session.notes.emplace_back("machine_log", QFileInfo(params.machineLog).fileName().toStdString());
    for (const QString& log : logs)
        session.notes.emplace_back("ballbar_log", QFileInfo(log).fileName().toStdString());
    if (const QString sha = recordingsSha256(params.machineLog, logs); !sha.isEmpty())
        session.notes.emplace_back("recordings_sha256", sha.toStdString());
    if (!params.program.isEmpty())
        session.notes.emplace_back("program", QFileInfo(params.program).fileName().toStdString());
    if (!params.poses.isEmpty())
        session.notes.emplace_back("poses", QFileInfo(params.poses).fileName().toStdString());
    if (progress)
        progress(1.0);
    return out;
}

QString recordingsSha256(const QString& machineLog, const QStringList& ballbarLogs)
{
    return storage::sha256OfFiles(QStringList{machineLog} + ballbarLogs);
}

} // namespace hc::core
