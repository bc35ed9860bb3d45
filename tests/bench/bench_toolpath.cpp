// `compensate` benchmark (issue 10): a 1 000 000-point CSV tool path (a five-axis helix about
// (0, 0, 1550), radius 60 mm, the tool tilt changing between 5° and 25°, points 0.1 mm apart, or
// 1 mm apart where blocks must be inserted) compensated at 1 µm / 10 arcsec on an identified
// model, file to file as the command runs it: read, compensate, write the axis program.
// Target: ≥ 100 000 input points per second per core, memory ≤ 100 MB whatever the length
// (scripts/bench-compensate.sh measures the command's maximum RSS with /usr/bin/time -v).
//
//   hybridcal-bench-toolpath                                   the benchmarks
//   hybridcal-bench-toolpath --write-path FILE POINTS SPACING  only write the path (for the script)

#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "solver/ToolPathCompensation.h"
#include "storage/AtomicFile.h"
#include "storage/AxisProgramFile.h"
#include "storage/ToolPathFile.h"

#include <benchmark/benchmark.h>

#include <QByteArray>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The benchmark's path: `points` points `spacing` mm apart along a helix of radius 60 mm rising
/// 40 mm over the whole path, the tool tilted outwards by 15° ± 10° (six periods over the path).
bool writeHelixPath(const QString& path, long points, double spacing)
{
    storage::AtomicStreamWriter out(path);
    if (!out.open())
        return false;
    QByteArray text = "# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n";
    const double turns = static_cast<double>(points) * spacing / (2 * kPi * 60);
    char line[256];
    for (long k = 0; k < points; ++k) {
        const double s = static_cast<double>(k) / static_cast<double>(points - 1);
        const double phi = 2 * kPi * turns * s;
        const double tilt = (15 + 10 * std::sin(12 * kPi * s)) * kPi / 180;
        const int n = std::snprintf(line, sizeof line, "%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,2000\n", 60 * std::cos(phi), 60 * std::sin(phi),
                                    1530 + 40 * s, -std::sin(tilt) * std::cos(phi), -std::sin(tilt) * std::sin(phi), -std::cos(tilt));
        text.append(line, n);
        if (text.size() > (1 << 20)) {
            if (!out.write(text))
                return false;
            text.clear();
        }
    }
    return out.write(text) && out.commit();
}

/// The paper's prototype calibrated from a simulated 32-pose session: the model compensated on.
const model::Machine& identifiedModel()
{
    static const model::Machine m = [] {
        model::Machine truth;
        truth.errors = solver::paperErrors(1);
        const auto plan = solver::planMeasurements(truth.geometry, solver::PlanOptions{});
        const auto session = solver::simulateSession(truth, solver::PlanOptions{}.centre, plan->poses, solver::SimulationOptions{});
        model::Machine model;
        model.errors = solver::calibrate(truth.geometry, *session, solver::IdentificationOptions{}).estimate;
        return model;
    }();
    return m;
}

const QString& pathFile(double spacing)
{
    static QTemporaryDir dir;
    static std::map<double, QString> files;
    auto it = files.find(spacing);
    if (it == files.end()) {
        const QString file = dir.filePath(u"path-%1.csv"_s.arg(spacing));
        if (!writeHelixPath(file, 1000000, spacing))
            std::abort();
        it = files.emplace(spacing, file).first;
    }
    return it->second;
}

/// Read, compensate and write, as `hybridcal compensate` does. Arguments: threads, spacing in µm.
void compensatePath(benchmark::State& state)
{
    const int threads = static_cast<int>(state.range(0));
    const double spacing = static_cast<double>(state.range(1)) * 1e-3;
    const QString& input = pathFile(spacing);
    QTemporaryDir outDir;
    const QString output = outDir.filePath(u"p.nc"_s);
    solver::ToolPathCompensationOptions options;
    options.threads = threads;
    std::int64_t points = 0, blocks = 0;
    for (auto _ : state) {
        storage::AxisProgramWriter writer(output);
        if (!writer.open({"compensated", {}}))
            std::abort();
        solver::ToolPathCompensator compensator(identifiedModel(), options, [&](const model::AxisBlock& b) -> std::expected<void, std::string> {
            if (!writer.write(b))
                return std::unexpected(std::string("write"));
            return {};
        });
        const auto read = storage::readToolPath(input, [&](const model::ToolPathItem& item) -> std::expected<void, storage::FileError> {
            if (!compensator.add(item))
                return std::unexpected(storage::FileError{});
            return {};
        });
        const auto summary = compensator.finish();
        if (!read || !summary || !writer.commit())
            std::abort();
        points = summary->inputPoints;
        blocks = summary->outputBlocks;
    }
    state.SetItemsProcessed(state.iterations() * points);
    state.counters["output_blocks"] = static_cast<double>(blocks);
}

} // namespace

BENCHMARK(compensatePath)->ArgsProduct({{1, 2}, {100, 1000}})->ArgNames({"threads", "spacing_um"})->UseRealTime()
    ->Unit(benchmark::kSecond)->Iterations(1);

int main(int argc, char** argv)
{
    if (argc == 5 && std::strcmp(argv[1], "--write-path") == 0)
        return writeHelixPath(QString::fromLocal8Bit(argv[2]), std::atol(argv[3]), std::atof(argv[4])) ? 0 : 1;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
