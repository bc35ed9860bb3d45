// Recordings (machine-io §3): `assemble` (machine log + ball-bar log → session) and
// `simulate-recordings` (both logs of an axis program run on the virtual prototype).

#include "cli/Commands.h"

#include "core/RecordingAssembly.h"
#include "solver/RecordingSimulation.h"
#include "storage/AtomicFile.h"
#include "storage/AxisProgramFile.h"
#include "storage/RecordingFiles.h"
#include "storage/SessionFile.h"

#include <QFileInfo>

#include <memory>

using namespace Qt::Literals::StringLiterals;

namespace hc::cli {

namespace {

/// A number option without a default: absent means "not given" (estimated, none).
OptionSpec optionalReal(const QString& name, const QString& valueName, const QString& description, double min, double max)
{
    OptionSpec o = realOption(name, valueName, description, 0, min, max);
    o.defaultValue = QString();
    return o;
}

QJsonArray intArray(const std::vector<int>& values)
{
    QJsonArray a;
    for (const int v : values)
        a.append(v);
    return a;
}

CommandResult runAssemble(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out"_s}); !targets)
        return std::unexpected(targets.error());
    const auto machineLog = args.required(u"machine-log"_s);
    const auto ballbarLog = args.required(u"ballbar-log"_s);
    const auto out = args.required(u"out"_s);
    const auto centre = vector3(args, u"centre"_s);
    const auto minDwell = args.number(u"min-dwell-s"_s);
    const auto settle = args.number(u"settle-s"_s);
    const auto maxStd = args.number(u"max-std-um"_s);
    const auto range = args.number(u"range-mm"_s);
    if (const auto e = firstError(machineLog, ballbarLog, out, centre, minDwell, settle, maxStd, range))
        return std::unexpected(*e);
    if (args.has(u"program"_s) && args.has(u"poses"_s))
        return std::unexpected(CommandError{u"give --program or --poses, not both"_s});
    core::RecordingAssemblyParams p;
    p.machineLog = *machineLog;
    const QStringList ballbarLogs = args.values(u"ballbar-log"_s); // several bars: one per bar, in program order
    p.ballbarLog = ballbarLogs.front();
    p.laterBallbarLogs = ballbarLogs.mid(1);
    p.program = args.value(u"program"_s);
    p.poses = args.value(u"poses"_s);
    p.centre = *centre;
    p.options.minDwellSeconds = *minDwell;
    p.options.settleSeconds = *settle;
    p.options.maxStdUm = *maxStd;
    p.options.rangeMm = *range;
    p.rangeFromProgram = !args.has(u"range-mm"_s); // the program's header range_mm, else 1 mm
    if (args.has(u"clock-offset-s"_s)) {
        const auto offset = args.number(u"clock-offset-s"_s);
        if (!offset)
            return std::unexpected(offset.error());
        p.options.clockOffsetSeconds = *offset;
    }
    const auto assembled = core::assembleRecordings(p);
    if (!assembled)
        return std::unexpected(CommandError{assembled.error().message, assembled.error().badInput ? 2 : 1});
    const solver::AssemblyResult& r = assembled->result;
    if (const auto written = storage::writeSessionFile(*out, r.session); !written)
        return std::unexpected(CommandError{written.error().toString()});

    QJsonArray leftOut;
    for (const solver::LeftOutDwell& d : r.leftOut) {
        QJsonObject o{{u"start_s"_s, d.start}, {u"end_s"_s, d.end}, {u"reason"_s, QString::fromStdString(d.reason)}};
        if (d.pose)
            o.insert(u"pose"_s, *d.pose);
        leftOut.append(o);
    }
    QJsonObject result{{u"session"_s, *out},
                       {u"measurements"_s, static_cast<int>(r.session.measurements.size())},
                       {u"dwells"_s, r.dwells},
                       {u"left_out"_s, leftOut},
                       {u"missing_poses"_s, intArray(r.missingPoses)},
                       {u"revisited_poses"_s, intArray(r.revisitedPoses)},
                       {u"clock_offset_s"_s, r.clockOffsetSeconds},
                       {u"clock_offset_estimated"_s, r.clockOffsetEstimated},
                       {u"max_std_um"_s, r.maxStdUm},
                       {u"machine_rows"_s, static_cast<double>(assembled->machineRows)},
                       {u"ballbar_rows"_s, static_cast<double>(assembled->ballbarRows)},
                       {u"window"_s, assembled->programmedWindows > 0 ? u"programmed dwell"_s : u"whole dwell"_s},
                       {u"programmed_windows"_s, assembled->programmedWindows},
                       {u"range_mm"_s, assembled->rangeMm}};
    if (!p.laterBallbarLogs.isEmpty()) {
        QJsonArray logs;
        for (const QString& log : ballbarLogs)
            logs.append(log);
        result.insert(u"ballbar_logs"_s, logs);
    }
    return result;
}

std::expected<std::vector<int>, CommandError> poseList(const Arguments& args, const QString& name)
{
    std::vector<int> poses;
    if (!args.has(name))
        return poses;
    const QString text = args.value(name);
    for (const QString& item : text.split(u',')) {
        bool ok = false;
        const int k = item.trimmed().toInt(&ok);
        if (!ok || k < 1)
            return std::unexpected(CommandError{u"--%1 '%2': give pose numbers, e.g. 3 or 3,7"_s.arg(name, text.left(60))});
        poses.push_back(k);
    }
    return poses;
}

/// The bars a program names in its M00 stops (attach / change to), in program order.
std::vector<double> programBars(const std::vector<model::AxisBlock>& program)
{
    std::vector<double> bars;
    for (const model::AxisBlock& b : program)
        if (b.kind == model::AxisBlock::Kind::Code && (b.text.starts_with("M00") || b.text.starts_with("M0 ")))
            if (const auto stop = solver::barStopComment(b.comment); stop && !stop->removal)
                bars.push_back(stop->mm);
    return bars;
}

CommandResult runSimulateRecordings(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out-machine"_s}); !targets)
        return std::unexpected(targets.error());
    const auto programPath = args.required(u"program"_s);
    const auto truthPath = args.required(u"truth"_s);
    const auto outMachine = args.required(u"out-machine"_s);
    const auto outBallbar = args.required(u"out-ballbar"_s);
    const auto centre = vector3(args, u"centre"_s);
    const auto rate = args.number(u"rate-hz"_s);
    const auto ballbarRate = args.number(u"ballbar-rate-hz"_s);
    const auto offset = args.number(u"clock-offset-s"_s);
    const auto noise = args.number(u"noise-um"_s);
    const auto encoderNoise = args.number(u"encoder-noise-um"_s);
    const auto machineExtra = args.number(u"machine-extra-s"_s);
    const auto ballbarExtra = args.number(u"ballbar-extra-s"_s);
    const auto seed = args.seed(u"seed"_s);
    const auto disturbed = poseList(args, u"disturb-pose"_s);
    if (const auto e = firstError(programPath, truthPath, outMachine, outBallbar, centre, rate, ballbarRate, offset, noise,
                                  encoderNoise, machineExtra, ballbarExtra, seed, disturbed))
        return std::unexpected(*e);
    std::optional<double> liftAfter;
    if (args.has(u"lift-bar-after-s"_s)) {
        const auto lift = args.number(u"lift-bar-after-s"_s);
        if (!lift)
            return std::unexpected(lift.error());
        liftAfter = *lift;
    }
    const auto truth = machineFromParams(*truthPath);
    if (!truth)
        return std::unexpected(truth.error());
    std::vector<model::AxisBlock> program;
    const auto read = storage::readAxisProgram(*programPath, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        if (program.size() >= 10'000'000)
            return std::unexpected(storage::FileError{*programPath, b.line, 0, u"more than 10 000 000 blocks"_s});
        program.push_back(b);
        return {};
    });
    if (!read)
        return std::unexpected(CommandError{read.error().toString()});

    // A program on several bars names them in its M00 stops; each bar's log is its own file,
    // `--out-ballbar` with {bar} standing for the bar's length.
    const std::vector<double> namedBars = programBars(program);
    solver::RecordingSimulationOptions o;
    QStringList ballbarFiles;
    if (namedBars.empty()) {
        if (!args.has(u"bar-mm"_s))
            return std::unexpected(CommandError{u"--bar-mm is required (the program does not name its bar)"_s});
        const auto bar = args.number(u"bar-mm"_s);
        if (!bar)
            return std::unexpected(bar.error());
        o.barLengthMm = *bar;
        ballbarFiles << QString(*outBallbar).replace(u"{bar}"_s, numberText(o.barLengthMm));
    } else {
        QStringList names;
        for (const double b : namedBars)
            names << numberText(b);
        if (args.has(u"bar-mm"_s))
            return std::unexpected(CommandError{
                u"the program names its bars (%1 mm): give --bar-mm only for a program on one bar"_s.arg(names.join(u", "))});
        if (namedBars.size() > 1 && !outBallbar->contains(u"{bar}"_s))
            return std::unexpected(CommandError{u"the program runs on %1 bars (%2 mm): --out-ballbar must name a file per bar with "
                                                u"{bar} (e.g. b-{bar}.csv)"_s.arg(namedBars.size())
                                                    .arg(names.join(u", "))});
        o.barLengthMm = namedBars.front();
        for (const QString& n : names) {
            const QString file = QString(*outBallbar).replace(u"{bar}"_s, n);
            if (ballbarFiles.contains(file))
                return std::unexpected(CommandError{u"the program attaches the %1 mm bar twice: --out-ballbar would name one file for two logs"_s.arg(n)});
            ballbarFiles << file;
        }
    }
    for (const QString& file : ballbarFiles) {
        if (QFileInfo(*outMachine).absoluteFilePath() == QFileInfo(file).absoluteFilePath())
            return std::unexpected(CommandError{u"--out-machine and --out-ballbar name the same file"_s});
        if (const auto target = storage::checkOutputTarget(file); !target)
            return std::unexpected(CommandError{target.error().toString()});
    }

    o.centre = *centre;
    o.machineRateHz = *rate;
    o.ballbarRateHz = *ballbarRate;
    o.clockOffsetSeconds = *offset;
    o.ballbarNoiseUm = *noise;
    o.encoderNoiseUm = *encoderNoise;
    o.machineExtraSeconds = *machineExtra;
    o.ballbarExtraSeconds = *ballbarExtra;
    o.seed = *seed;
    o.disturbedPoses = *disturbed;
    if (liftAfter)
        o.liftBarAfterSeconds = *liftAfter;
    if (const std::string problem = o.validate(); !problem.empty())
        return std::unexpected(CommandError{QString::fromStdString(problem)});

    const std::vector<std::pair<std::string, std::string>> metadata{
        {"note", "virtual prototype run of " + QFileInfo(*programPath).fileName().toStdString()}};
    // The logs are saved all or nothing (storage::StagedFiles): each written to a temporary,
    // then every target replaced, or none.
    storage::RecordingWriter machineOut(*outMachine, true);
    std::vector<std::unique_ptr<storage::RecordingWriter>> ballbarOut;
    if (const auto opened = machineOut.openMachineLog(metadata); !opened)
        return std::unexpected(CommandError{opened.error().toString()});
    std::optional<storage::FileError> writeError;
    QString logError;
    const auto summary = solver::simulateRecordings(
        *truth, program, o,
        [&](const model::MachineSample& s) {
            if (auto w = machineOut.write(s); !w)
                writeError = w.error();
            return !writeError;
        },
        [&](const model::BallbarSample& s) {
            if (auto w = ballbarOut.back()->write(s); !w)
                writeError = w.error();
            return !writeError;
        },
        [&](int index, double barMm) {
            if (index >= ballbarFiles.size()) { // the simulation found a bar the scan did not (cannot happen)
                logError = u"the program's bar changes could not be followed"_s;
                return false;
            }
            ballbarOut.push_back(std::make_unique<storage::RecordingWriter>(ballbarFiles[index], true));
            if (auto opened = ballbarOut.back()->openBallbarLog(barMm, metadata); !opened)
                writeError = opened.error();
            return !writeError;
        });
    if (writeError)
        return std::unexpected(CommandError{writeError->toString(), 1});
    if (!logError.isEmpty())
        return std::unexpected(CommandError{logError, 1});
    if (!summary)
        return std::unexpected(CommandError{QString::fromStdString(summary.error().message), 1});
    if (ballbarOut.size() != static_cast<std::size_t>(ballbarFiles.size()))
        return std::unexpected(CommandError{u"the program's bar changes could not be followed"_s, 1});
    // Every log complete and synced in its temporary before any replaces its target; then all
    // are renamed, and a failed rename restores the targets renamed before it. What remains is
    // the window of the renames themselves: a crash between two leaves some logs new.
    storage::StagedFiles staged;
    if (const auto written = machineOut.stageInto(staged); !written)
        return std::unexpected(CommandError{written.error().toString(), 1});
    for (const auto& log : ballbarOut)
        if (const auto written = log->stageInto(staged); !written)
            return std::unexpected(CommandError{written.error().toString(), 1});
    if (const auto committed = staged.commit(); !committed)
        return std::unexpected(CommandError{committed.error().toString(), 1});
    staged.finish();
    QJsonArray logs;
    for (std::size_t k = 0; k < ballbarOut.size(); ++k) {
        logs.append(QJsonObject{{u"file"_s, ballbarFiles[static_cast<qsizetype>(k)]},
                                {u"bar_mm"_s, summary->bars[k]},
                                {u"rows"_s, static_cast<double>(summary->ballbarRowsPerLog[k])}});
    }
    QJsonObject result{{u"machine_log"_s, *outMachine},
                       {u"ballbar_log"_s, ballbarFiles.front()},
                       {u"machine_rows"_s, static_cast<double>(summary->machineRows)},
                       {u"ballbar_rows"_s, static_cast<double>(summary->ballbarRows)},
                       {u"ballbar_out_of_range"_s, static_cast<double>(summary->ballbarOutOfRange)},
                       {u"program_seconds"_s, summary->programSeconds},
                       {u"poses"_s, summary->poses},
                       {u"clock_offset_s"_s, o.clockOffsetSeconds}};
    if (namedBars.size() > 1)
        result.insert(u"ballbar_logs"_s, logs);
    return result;
}

} // namespace

CommandInfo assembleCommand()
{
    const solver::AssemblyOptions o;
    return {{.name = u"assemble"_s,
             .summary = u"turn a machine log and a ball-bar log into a session (dwells, clock offset, averages, planned poses)"_s,
             .details = u"Nothing is written when the run cannot be assembled: no dwell, the clock offset not found, or fewer than "
                        u"19 measurements; on several bars also a ball-bar log of a bar the plan does not use, logs overlapping in "
                        u"time or out of program order, a length beyond --range-mm of its pose's bar."_s,
             .options = {requiredOption(u"machine-log"_s, u"M.csv"_s, u"the controller's axis trace"_s),
                         repeatable(requiredOption(u"ballbar-log"_s, u"B.csv"_s,
                                                   u"the ball-bar's time-stamped stream; on several bars one per bar, in program order"_s)),
                         requiredOption(u"centre"_s, u"x,y,z"_s, u"nominal ball-bar centre (mm)"_s),
                         valueOption(u"program"_s, u"P.nc"_s, u"match dwells to the poses of this measurement program"_s),
                         valueOption(u"poses"_s, u"poses.csv"_s, u"match dwells to the poses of this pose sheet"_s),
                         optionalReal(u"clock-offset-s"_s, u"s"_s, u"ball-bar time minus machine time (estimated when absent)"_s, -1e6, 1e6),
                         realOption(u"min-dwell-s"_s, u"s"_s, u"shortest dwell"_s, o.minDwellSeconds, 0.01, 3600),
                         realOption(u"settle-s"_s, u"s"_s, u"left out at the start of each dwell"_s, o.settleSeconds, 0, 3600),
                         realOption(u"max-std-um"_s, u"um"_s, u"largest ball-bar standard deviation of a kept dwell"_s, o.maxStdUm, 1e-6, 1000),
                         realOption(u"range-mm"_s, u"mm"_s,
                                    u"several bars: a length further than this from its pose's bar is refused (default: the program's "
                                    u"range_mm, else 1)"_s,
                                    o.rangeMm, 1e-3, 10),
                         requiredOption(u"out"_s, u"S.csv"_s, u"the session file to write"_s)}},
            &runAssemble};
}

CommandInfo simulateRecordingsCommand()
{
    const solver::RecordingSimulationOptions o;
    return {{.name = u"simulate-recordings"_s,
             .summary = u"run an axis program on the virtual prototype and write the machine log and the ball-bar log"_s,
             .details = u"Settling transients after each move, encoder and ball-bar noise, readings beyond the ±1 mm range absent, a "
                        u"clock offset, vibrating dwells (--disturb-pose)."_s,
             .options = {requiredOption(u"program"_s, u"P.nc"_s, u"the axis program"_s),
                         requiredOption(u"truth"_s, u"T.json"_s, u"the prototype's true errors"_s),
                         requiredOption(u"centre"_s, u"x,y,z"_s, u"nominal ball-bar centre (mm)"_s),
                         optionalReal(u"bar-mm"_s, u"L"_s, u"the bar's calibrated length (mm; required unless the program names its bars)"_s, 1, 2000),
                         requiredOption(u"out-machine"_s, u"M.csv"_s, u"the machine log to write"_s),
                         requiredOption(u"out-ballbar"_s, u"B.csv"_s, u"the ball-bar log to write; on several bars one per bar, {bar} standing for its length"_s),
                         realOption(u"rate-hz"_s, u"Hz"_s, u"machine log rate"_s, o.machineRateHz, 10, 100000),
                         realOption(u"ballbar-rate-hz"_s, u"Hz"_s, u"ball-bar rate"_s, o.ballbarRateHz, 0.1, 100000),
                         realOption(u"clock-offset-s"_s, u"s"_s, u"ball-bar time minus machine time"_s, o.clockOffsetSeconds, -1e5, 1e5),
                         realOption(u"noise-um"_s, u"a"_s, u"ball-bar noise, uniform ±a (µm)"_s, o.ballbarNoiseUm, 0, 1000),
                         realOption(u"encoder-noise-um"_s, u"a"_s, u"encoder noise, uniform ±a µm and ±a arcsec"_s, o.encoderNoiseUm, 0, 1000),
                         realOption(u"machine-extra-s"_s, u"s"_s, u"the machine log goes on this long after M30"_s, 0, 0, 1e5),
                         realOption(u"ballbar-extra-s"_s, u"s"_s, u"the ball-bar log goes on this long after M30"_s, 0, 0, 1e5),
                         valueOption(u"seed"_s, u"N"_s, u"random seed"_s, u"1"_s),
                         valueOption(u"disturb-pose"_s, u"K[,K…]"_s, u"the bar vibrates during these poses' dwells"_s),
                         optionalReal(u"lift-bar-after-s"_s, u"s"_s,
                                      u"several bars: each log goes on through the stop that removes its bar, lifted this long into it"_s,
                                      0, 1e5)}},
            &runSimulateRecordings};
}

} // namespace hc::cli
