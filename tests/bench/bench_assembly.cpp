// Assembly of a one-hour run at 1 kHz (issue 9, "a one-hour run at 1 kHz is 3.6 M rows and
// must assemble in seconds with bounded memory"): the paper plan with 200 poses and 9 s dwells
// (tests/MeasurementProgram.h), run on the paper prototype by the recording simulation at
// 1 kHz (machine) and 50 Hz (ball-bar) with a 73.21 s clock offset, 0.2 µm ball-bar and
// 0.05 µm encoder noise, pose 17 vibrating. The logs are written once into
// $HYBRIDCAL_BENCH_DIR (default: a temporary folder) and kept there, so that the command
//     /usr/bin/time -v build/bin/hybridcal assemble --machine-log DIR/hour-machine.csv
//         --ballbar-log DIR/hour-ballbar.csv --centre 0,0,1500 --program DIR/hour.nc --out DIR/s.csv
// can measure the peak memory (README). Measured here: the whole assembly as the command runs it
// (offset estimated: one pass over the machine log, two over the ball-bar log).

#include "core/RecordingAssembly.h"
#include "solver/RecordingSimulation.h"
#include "storage/ParameterFile.h"
#include "storage/RecordingFiles.h"
#include "tests/MeasurementProgram.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

QString benchDir()
{
    static QTemporaryDir temporary;
    static const QString dir = qEnvironmentVariableIsSet("HYBRIDCAL_BENCH_DIR") ? qEnvironmentVariable("HYBRIDCAL_BENCH_DIR") : temporary.path();
    QDir().mkpath(dir);
    return dir;
}

struct HourRun {
    QString program, machine, ballbar;
    qint64 machineRows = 0;
};

const HourRun& hourRun()
{
    static const HourRun run = [] {
        HourRun r;
        r.program = benchDir() + u"/hour.nc"_s;
        r.machine = benchDir() + u"/hour-machine.csv"_s;
        r.ballbar = benchDir() + u"/hour-ballbar.csv"_s;
        test::ProgramOptions p;
        p.plan.points = 200;
        p.dwellSeconds = 9.0;
        const auto written = test::writeMeasurementProgram(r.program, p);
        if (!written)
            qFatal("program: %s", qPrintable(written.error()));
        std::vector<model::AxisBlock> blocks;
        if (!storage::readAxisProgram(r.program, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
                blocks.push_back(b);
                return {};
            }))
            qFatal("cannot read the program back");
        const auto truth = storage::readParameterFile(QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/truth-paper.json"));
        if (!truth)
            qFatal("%s", qPrintable(truth.error().toString()));
        solver::RecordingSimulationOptions s;
        s.machineRateHz = 1000;
        s.ballbarRateHz = 50;
        s.clockOffsetSeconds = 73.21;
        s.ballbarNoiseUm = 0.2;
        s.encoderNoiseUm = 0.05;
        s.disturbedPoses = {17};
        storage::RecordingWriter machine(r.machine), ballbar(r.ballbar);
        if (!machine.openMachineLog() || !ballbar.openBallbarLog(s.barLengthMm))
            qFatal("cannot open the logs");
        const auto summary = solver::simulateRecordings(
            {model::MachineGeometry{}, truth->values}, blocks, s, [&](const model::MachineSample& m) { return machine.write(m).has_value(); },
            [&](const model::BallbarSample& b) { return ballbar.write(b).has_value(); });
        if (!summary || !machine.commit() || !ballbar.commit())
            qFatal("simulation failed");
        r.machineRows = summary->machineRows;
        fprintf(stderr, "logs in %s: %lld machine rows (%.0f s), %lld ball-bar rows\n", qPrintable(benchDir()),
                static_cast<long long>(summary->machineRows), summary->programSeconds, static_cast<long long>(summary->ballbarRows));
        return r;
    }();
    return run;
}

void assembleOneHourAt1kHz(benchmark::State& state)
{
    const HourRun& run = hourRun();
    core::RecordingAssemblyParams p;
    p.machineLog = run.machine;
    p.ballbarLog = run.ballbar;
    p.program = run.program;
    for (auto _ : state) {
        const auto out = core::assembleRecordings(p);
        if (!out) {
            state.SkipWithError(qPrintable(out.error().message));
            break;
        }
        state.counters["measurements"] = static_cast<double>(out->result.session.measurements.size());
        state.counters["offset_ms_error"] = (out->result.clockOffsetSeconds - 73.21) * 1000.0;
        state.counters["peak_buffered"] = static_cast<double>(out->peakBufferedSamples);
        benchmark::DoNotOptimize(out);
    }
    state.counters["machine_rows"] = static_cast<double>(run.machineRows);
    state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(run.machineRows), benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK(assembleOneHourAt1kHz)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
