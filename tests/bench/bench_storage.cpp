// Storage benchmarks (issue: workstation data, "Performance"): the storage share of a
// 200 000-sample trace import (read, validate, SHA-256, store; no ISO 230-4 analysis: the whole
// import of the documented worst case is in bench_trace.cpp), import a 32-pose session
// (≤ 10 ms), list 10 000 sessions (≤ 50 ms), open one session with its latest calibration
// (≤ 5 ms). On SQLite files in a temporary folder.

#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionRepository.h"
#include "storage/TraceFile.h"

#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <numbers>

using namespace hc;
using namespace hc::storage;
using namespace Qt::Literals::StringLiterals;

namespace {

QTemporaryDir& scratch()
{
    static QTemporaryDir dir;
    return dir;
}

Database openFresh(const QString& name)
{
    const QString location = scratch().filePath(name);
    QFile::remove(location);
    auto db = Database::open(location);
    if (!db)
        qFatal("%s", qPrintable(db.error().message));
    return std::move(*db);
}

qint64 prototype(Database& db) { return ProfileRepository(db).findByName(QString::fromUtf16(kPaperPrototypeName))->id; }

QString traceFile()
{
    const QString path = scratch().filePath(u"trace-200k.csv"_s);
    if (QFile::exists(path))
        return path;
    model::CircularTrace t;
    t.radius = 150;
    for (int d = 0; d < 2; ++d)
        for (int k = 0; k < 100'000; ++k) {
            const double angle = 360.0 * k / 100'000;
            const double a = angle * std::numbers::pi / 180;
            t.samples.push_back({angle, 3 * std::cos(2 * a) + 1.5 * std::sin(a) + (d ? -0.2 : 0.2),
                                 d ? model::Direction::Cw : model::Direction::Ccw});
        }
    if (!writeTraceFile(path, t))
        qFatal("cannot write the trace");
    return path;
}

const QString kSession = QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv");

/// Read, validate, checksum and store a 200 000-sample trace file (a smooth synthetic trace,
/// without the analysis that `import-trace` adds: see bench_trace.cpp for the whole import).
void importTrace200k(benchmark::State& state)
{
    Database db = openFresh(u"trace.sqlite"_s);
    const qint64 profile = prototype(db);
    const QString path = traceFile();
    for (auto _ : state) {
        auto record = readTraceForImport(path);
        if (!record)
            state.SkipWithError("trace refused");
        record->profileId = profile;
        benchmark::DoNotOptimize(CircularTestRepository(db).add(*record));
    }
    state.counters["samples"] = 200'000;
}

/// Store only (the trace already parsed): the database share of the import.
void storeTrace200k(benchmark::State& state)
{
    Database db = openFresh(u"trace-store.sqlite"_s);
    auto record = readTraceForImport(traceFile());
    record->profileId = prototype(db);
    for (auto _ : state)
        benchmark::DoNotOptimize(CircularTestRepository(db).add(*record));
}

void importSession32(benchmark::State& state)
{
    Database db = openFresh(u"session.sqlite"_s);
    const qint64 profile = prototype(db);
    for (auto _ : state) {
        const auto imported = importSessionFile(db, kSession, profile);
        if (!imported)
            state.SkipWithError("import failed");
    }
}

/// A database with 10 000 sessions of 32 poses, each with a calibration.
Database& tenThousand()
{
    static Database db = [] {
        Database d = openFresh(u"10k.sqlite"_s);
        auto record = readSessionForImport(kSession);
        record->profileId = prototype(d);
        SessionRepository sessions(d);
        CalibrationRepository calibrations(d);
        auto filled = d.write([&]() -> std::expected<void, StorageError> {
            for (int i = 0; i < 10'000; ++i) {
                const auto id = sessions.add(*record);
                if (!id)
                    return std::unexpected(id.error());
                CalibrationRecord c;
                c.sessionId = *id;
                c.reportJson = QByteArray(4000, 'x');
                if (auto cal = calibrations.add(c); !cal)
                    return std::unexpected(cal.error());
            }
            return {};
        });
        if (!filled)
            qFatal("%s", qPrintable(filled.error().message));
        return d;
    }();
    return db;
}

void listSessions10k(benchmark::State& state)
{
    Database& db = tenThousand();
    for (auto _ : state) {
        const auto list = SessionRepository(db).list();
        if (!list || list->size() != 10'000)
            state.SkipWithError("wrong list");
        benchmark::DoNotOptimize(list);
    }
}

void openSessionWithLatestCalibration(benchmark::State& state)
{
    Database& db = tenThousand();
    qint64 id = 4321;
    for (auto _ : state) {
        const auto session = SessionRepository(db).get(id);
        const auto calibration = CalibrationRepository(db).latest(id);
        if (!session || !calibration || !*calibration)
            state.SkipWithError("missing");
        benchmark::DoNotOptimize(session);
        id = id % 10'000 + 1;
    }
}

} // namespace

BENCHMARK(importTrace200k)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(storeTrace200k)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(importSession32)->Unit(benchmark::kMillisecond);
BENCHMARK(listSessions10k)->Unit(benchmark::kMillisecond);
BENCHMARK(openSessionWithLatestCalibration)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
