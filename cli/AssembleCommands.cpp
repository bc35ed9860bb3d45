// Recordings (machine-io §3): `assemble` (machine log + ball-bar log → session) and
// `simulate-recordings` (both logs of an axis program run on the virtual prototype).

#include "cli/Commands.h"

#include "core/RecordingAssembly.h"
#include "solver/RecordingSimulation.h"
#include "storage/AxisProgramFile.h"
#include "storage/RecordingFiles.h"
#include "storage/SessionFile.h"

#include <QFileInfo>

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
    if (const auto e = firstError(machineLog, ballbarLog, out, centre, minDwell, settle, maxStd))
        return std::unexpected(*e);
    if (args.has(u"program"_s) && args.has(u"poses"_s))
        return std::unexpected(CommandError{u"give --program or --poses, not both"_s});
    core::RecordingAssemblyParams p;
    p.machineLog = *machineLog;
    p.ballbarLog = *ballbarLog;
    p.program = args.value(u"program"_s);
    p.poses = args.value(u"poses"_s);
    p.centre = *centre;
    p.options.minDwellSeconds = *minDwell;
    p.options.settleSeconds = *settle;
    p.options.maxStdUm = *maxStd;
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
                       {u"ballbar_rows"_s, static_cast<double>(assembled->ballbarRows)}};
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

CommandResult runSimulateRecordings(const Arguments& args)
{
    if (const auto targets = checkOutputTargets(args, {u"out-machine"_s, u"out-ballbar"_s}); !targets)
        return std::unexpected(targets.error());
    const auto programPath = args.required(u"program"_s);
    const auto truthPath = args.required(u"truth"_s);
    const auto outMachine = args.required(u"out-machine"_s);
    const auto outBallbar = args.required(u"out-ballbar"_s);
    const auto centre = vector3(args, u"centre"_s);
    const auto bar = args.number(u"bar-mm"_s);
    const auto rate = args.number(u"rate-hz"_s);
    const auto ballbarRate = args.number(u"ballbar-rate-hz"_s);
    const auto offset = args.number(u"clock-offset-s"_s);
    const auto noise = args.number(u"noise-um"_s);
    const auto encoderNoise = args.number(u"encoder-noise-um"_s);
    const auto machineExtra = args.number(u"machine-extra-s"_s);
    const auto ballbarExtra = args.number(u"ballbar-extra-s"_s);
    const auto seed = args.seed(u"seed"_s);
    const auto disturbed = poseList(args, u"disturb-pose"_s);
    if (const auto e = firstError(programPath, truthPath, outMachine, outBallbar, centre, bar, rate, ballbarRate, offset, noise,
                                  encoderNoise, machineExtra, ballbarExtra, seed, disturbed))
        return std::unexpected(*e);
    if (QFileInfo(*outMachine).absoluteFilePath() == QFileInfo(*outBallbar).absoluteFilePath())
        return std::unexpected(CommandError{u"--out-machine and --out-ballbar name the same file"_s});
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

    solver::RecordingSimulationOptions o;
    o.centre = *centre;
    o.barLengthMm = *bar;
    o.machineRateHz = *rate;
    o.ballbarRateHz = *ballbarRate;
    o.clockOffsetSeconds = *offset;
    o.ballbarNoiseUm = *noise;
    o.encoderNoiseUm = *encoderNoise;
    o.machineExtraSeconds = *machineExtra;
    o.ballbarExtraSeconds = *ballbarExtra;
    o.seed = *seed;
    o.disturbedPoses = *disturbed;
    if (const std::string problem = o.validate(); !problem.empty())
        return std::unexpected(CommandError{QString::fromStdString(problem)});

    const std::vector<std::pair<std::string, std::string>> metadata{
        {"note", "virtual prototype run of " + QFileInfo(*programPath).fileName().toStdString()}};
    storage::RecordingWriter machineOut(*outMachine), ballbarOut(*outBallbar);
    if (const auto opened = machineOut.openMachineLog(metadata); !opened)
        return std::unexpected(CommandError{opened.error().toString()});
    if (const auto opened = ballbarOut.openBallbarLog(o.barLengthMm, metadata); !opened)
        return std::unexpected(CommandError{opened.error().toString()});
    std::optional<storage::FileError> writeError;
    const auto summary = solver::simulateRecordings(
        *truth, program, o,
        [&](const model::MachineSample& s) {
            if (auto w = machineOut.write(s); !w)
                writeError = w.error();
            return !writeError;
        },
        [&](const model::BallbarSample& s) {
            if (auto w = ballbarOut.write(s); !w)
                writeError = w.error();
            return !writeError;
        });
    if (writeError)
        return std::unexpected(CommandError{writeError->toString(), 1});
    if (!summary)
        return std::unexpected(CommandError{QString::fromStdString(summary.error().message), 1});
    // Both logs are complete before either replaces its target.
    if (const auto committed = machineOut.commit(); !committed)
        return std::unexpected(CommandError{committed.error().toString(), 1});
    if (const auto committed = ballbarOut.commit(); !committed)
        return std::unexpected(CommandError{committed.error().toString(), 1});
    return QJsonObject{{u"machine_log"_s, *outMachine},
                       {u"ballbar_log"_s, *outBallbar},
                       {u"machine_rows"_s, static_cast<double>(summary->machineRows)},
                       {u"ballbar_rows"_s, static_cast<double>(summary->ballbarRows)},
                       {u"ballbar_out_of_range"_s, static_cast<double>(summary->ballbarOutOfRange)},
                       {u"program_seconds"_s, summary->programSeconds},
                       {u"poses"_s, summary->poses},
                       {u"clock_offset_s"_s, o.clockOffsetSeconds}};
}

} // namespace

CommandInfo assembleCommand()
{
    const solver::AssemblyOptions o;
    return {{.name = u"assemble"_s,
             .summary = u"turn a machine log and a ball-bar log into a session (dwells, clock offset, averages, planned poses)"_s,
             .details = u"Nothing is written when the run cannot be assembled: no dwell, the clock offset not found, or fewer than "
                        u"19 measurements."_s,
             .options = {requiredOption(u"machine-log"_s, u"M.csv"_s, u"the controller's axis trace"_s),
                         requiredOption(u"ballbar-log"_s, u"B.csv"_s, u"the ball-bar's time-stamped stream"_s),
                         requiredOption(u"centre"_s, u"x,y,z"_s, u"nominal ball-bar centre (mm)"_s),
                         valueOption(u"program"_s, u"P.nc"_s, u"match dwells to the poses of this measurement program"_s),
                         valueOption(u"poses"_s, u"poses.csv"_s, u"match dwells to the poses of this pose sheet"_s),
                         optionalReal(u"clock-offset-s"_s, u"s"_s, u"ball-bar time minus machine time (estimated when absent)"_s, -1e6, 1e6),
                         realOption(u"min-dwell-s"_s, u"s"_s, u"shortest dwell"_s, o.minDwellSeconds, 0.01, 3600),
                         realOption(u"settle-s"_s, u"s"_s, u"left out at the start of each dwell"_s, o.settleSeconds, 0, 3600),
                         realOption(u"max-std-um"_s, u"um"_s, u"largest ball-bar standard deviation of a kept dwell"_s, o.maxStdUm, 1e-6, 1000),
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
                         mandatory(realOption(u"bar-mm"_s, u"L"_s, u"the bar's calibrated length (mm)"_s, o.barLengthMm, 1, 2000)),
                         requiredOption(u"out-machine"_s, u"M.csv"_s, u"the machine log to write"_s),
                         requiredOption(u"out-ballbar"_s, u"B.csv"_s, u"the ball-bar log to write"_s),
                         realOption(u"rate-hz"_s, u"Hz"_s, u"machine log rate"_s, o.machineRateHz, 10, 100000),
                         realOption(u"ballbar-rate-hz"_s, u"Hz"_s, u"ball-bar rate"_s, o.ballbarRateHz, 0.1, 100000),
                         realOption(u"clock-offset-s"_s, u"s"_s, u"ball-bar time minus machine time"_s, o.clockOffsetSeconds, -1e5, 1e5),
                         realOption(u"noise-um"_s, u"a"_s, u"ball-bar noise, uniform ±a (µm)"_s, o.ballbarNoiseUm, 0, 1000),
                         realOption(u"encoder-noise-um"_s, u"a"_s, u"encoder noise, uniform ±a µm and ±a arcsec"_s, o.encoderNoiseUm, 0, 1000),
                         realOption(u"machine-extra-s"_s, u"s"_s, u"the machine log goes on this long after M30"_s, 0, 0, 1e5),
                         realOption(u"ballbar-extra-s"_s, u"s"_s, u"the ball-bar log goes on this long after M30"_s, 0, 0, 1e5),
                         valueOption(u"seed"_s, u"N"_s, u"random seed"_s, u"1"_s),
                         valueOption(u"disturb-pose"_s, u"K[,K…]"_s, u"the bar vibrates during these poses' dwells"_s)}},
            &runSimulateRecordings};
}

} // namespace hc::cli
