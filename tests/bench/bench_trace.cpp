// Circular-test trace benchmarks on the documented worst case (issue 13, "Speed that was
// claimed"; README target: a 200 000-sample import ≤ 0.5 s): the trace that
//     hybridcal simulate --errors paper --seed 1 --out s.csv --truth-out T.json
//     hybridcal circle --truth T.json --points 100000 --out t.csv
// writes, 100 000 samples per direction on the paper's prototype. Measured: the ISO 230-4
// analysis alone (least-squares circles, minimum zone, hysteresis), the minimum zone alone,
// and the whole import of the file as `hybridcal import-trace` runs it (read, validate,
// SHA-256, analyse, store in SQLite); and `hybridcal diagnose` of the same trace (issue 11).

#include "core/TraceImport.h"
#include "solver/CircularAnalysis.h"
#include "solver/CircularTest.h"
#include "solver/Diagnostics.h"
#include "solver/Prototype.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/TraceFile.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QFile>
#include <QTemporaryDir>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

constexpr int kPointsPerDirection = 100'000;

QTemporaryDir& scratch()
{
    static QTemporaryDir dir;
    return dir;
}

/// The simulated trace (`circle --points 100000` on the paper truth of seed 1), written once
/// as `circle --out` writes it.
const QString& traceFile()
{
    static const QString path = [] {
        const model::Machine truth{model::MachineGeometry{}, solver::paperErrors(1)};
        solver::CircleOptions options;
        options.points = kPointsPerDirection;
        const auto sim = solver::simulateCircle(truth, nullptr, options);
        if (!sim)
            qFatal("the circle simulation failed: %s", sim.error().message.c_str());
        const QString file = scratch().filePath(u"circle-100000.csv"_s);
        if (!storage::writeTraceFile(file, sim->trace))
            qFatal("cannot write the trace");
        return file;
    }();
    return path;
}

/// The trace as the import reads it back from the file.
const model::CircularTrace& trace()
{
    static const model::CircularTrace t = [] {
        auto record = storage::readTraceForImport(traceFile());
        if (!record)
            qFatal("%s", qPrintable(record.error().toString()));
        if (record->trace.samples.size() != 2 * kPointsPerDirection)
            qFatal("the trace has %zu samples", record->trace.samples.size());
        return record->trace;
    }();
    return t;
}

void analyseTrace200k(benchmark::State& state)
{
    const model::CircularTrace& t = trace();
    for (auto _ : state) {
        auto analysis = solver::analyseTrace(t);
        if (!analysis)
            state.SkipWithError(analysis.error().message.c_str());
        benchmark::DoNotOptimize(analysis);
    }
    state.counters["samples"] = static_cast<double>(t.samples.size());
}

/// `hybridcal diagnose` without the file read: both directions onto the 1° grid, the plane fits
/// and the machine-axis fits along the commanded circle (issue 11: well under a second).
void diagnoseTrace200k(benchmark::State& state)
{
    const model::CircularTrace& t = trace();
    for (auto _ : state) {
        auto diagnostics = solver::diagnoseTrace(t);
        if (!diagnostics)
            state.SkipWithError(diagnostics.error().message.c_str());
        benchmark::DoNotOptimize(diagnostics);
    }
    state.counters["samples"] = static_cast<double>(t.samples.size());
}

/// The minimum zone of one direction (100 000 points) from its least-squares centre.
void minimumZone100k(benchmark::State& state)
{
    const auto points = solver::tracePoints(trace(), model::Direction::Ccw);
    const auto fit = solver::fitCircle(points);
    if (!fit)
        qFatal("%s", fit.error().message.c_str());
    for (auto _ : state) {
        const auto zone = solver::minimumZone(points, fit->centre);
        if (!zone.optimal)
            state.SkipWithError("the minimum zone was not found");
        benchmark::DoNotOptimize(zone);
        state.counters["linearisations"] = zone.iterations;
    }
}

/// `import-trace`: read, validate, SHA-256, analyse (core::prepareTraceImport), then store.
void importTrace200kWhole(benchmark::State& state)
{
    const QString location = scratch().filePath(u"import.sqlite"_s);
    QFile::remove(location);
    auto db = storage::Database::open(location);
    if (!db)
        qFatal("%s", qPrintable(db.error().message));
    const qint64 profile = storage::ProfileRepository(*db).findByName(QString::fromUtf16(storage::kPaperPrototypeName))->id;
    const QString& path = traceFile();
    for (auto _ : state) {
        auto record = core::prepareTraceImport(path);
        if (!record) {
            state.SkipWithError(qPrintable(record.error()));
            break;
        }
        record->profileId = profile;
        const auto id = storage::CircularTestRepository(*db).add(*record);
        if (!id)
            state.SkipWithError(qPrintable(id.error().message));
        benchmark::DoNotOptimize(id);
    }
    state.counters["samples"] = 2 * kPointsPerDirection;
}

} // namespace

BENCHMARK(analyseTrace200k)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(diagnoseTrace200k)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(minimumZone100k)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(importTrace200kWhole)->Unit(benchmark::kMillisecond)->MinTime(2.0);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
