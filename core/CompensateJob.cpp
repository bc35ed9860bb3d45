#include "core/CompensateJob.h"

#include "core/Tr.h"
#include "storage/AxisProgramFile.h"

#include <QElapsedTimer>
#include <QFileInfo>

#include <optional>

namespace hc::core {

QString toolPathFormatName(storage::ToolPathFormat format)
{
    switch (format) {
    case storage::ToolPathFormat::Csv:
        return QStringLiteral("csv");
    case storage::ToolPathFormat::Apt:
        return QStringLiteral("apt");
    case storage::ToolPathFormat::GCode:
        break;
    }
    return QStringLiteral("gcode");
}

namespace {

CompensateFailure failure(const QString& path, const solver::ToolPathError& e)
{
    const QString message = QString::fromStdString(e.message);
    const int exit = e.kind == solver::ToolPathError::Kind::Computation ? 1 : 2;
    if (e.line > 0)
        return {QStringLiteral("%1:%2: %3").arg(path).arg(e.line).arg(message), exit};
    return {e.kind == solver::ToolPathError::Kind::Output ? message : QStringLiteral("%1: %2").arg(path, message), exit};
}

std::string number(double v) { return QString::number(v, 'g', 12).toStdString(); }

} // namespace

std::expected<CompensateResult, CompensateFailure> compensateProgram(const CompensateParams& p, const storage::ToolPathProgress& onProgress,
                                                                     const std::atomic_bool* cancel)
{
    QElapsedTimer clock;
    clock.start();
    if (const std::string problem = p.options.validate(); !problem.empty())
        return std::unexpected(CompensateFailure{QString::fromStdString(problem)});
    const auto format = storage::detectToolPathFormat(p.input);
    if (!format)
        return std::unexpected(CompensateFailure{format.error().toString()});

    storage::AxisProgramHeader header;
    header.kind = "compensated";
    const auto& f = p.options.frame;
    header.metadata = {
        {"tool path", QFileInfo(p.input).fileName().toStdString()},
        {"format", toolPathFormatName(*format).toStdString()},
        {"model", p.modelLabel.isEmpty() ? std::string("nominal (uncompensated)") : p.modelLabel.toStdString()},
        {"profile", p.profileLabel.isEmpty() ? std::string("default geometry") : p.profileLabel.toStdString()},
        {"frame", number(f.origin.x()) + ',' + number(f.origin.y()) + ',' + number(f.origin.z()) + ',' + number(f.rotationDeg.x()) + ','
                      + number(f.rotationDeg.y()) + ',' + number(f.rotationDeg.z())},
        {"tolerance", number(p.options.toleranceUm) + " um, " + number(p.options.angleToleranceArcsec) + " arcsec"},
    };
    storage::AxisProgramWriter writer(p.output);
    if (auto opened = writer.open(header); !opened)
        return std::unexpected(CompensateFailure{opened.error().toString()});

    solver::ToolPathCompensator compensator(p.machine, p.options, [&](const model::AxisBlock& block) -> std::expected<void, std::string> {
        if (auto written = writer.write(block); !written)
            return std::unexpected(written.error().toString().toStdString());
        return {};
    });
    std::optional<solver::ToolPathError> refused;
    bool canceled = false;
    const auto read = storage::readToolPath(
        p.input, *format,
        [&](const model::ToolPathItem& item) -> std::expected<void, storage::FileError> {
            if (cancel && cancel->load()) {
                canceled = true;
                return std::unexpected(storage::FileError{p.input, item.line, 0, Tr::tr("canceled")});
            }
            if (auto added = compensator.add(item); !added) {
                refused = added.error();
                return std::unexpected(storage::FileError{p.input, item.line, 0, QString::fromStdString(added.error().message)});
            }
            return {};
        },
        onProgress);
    if (canceled)
        return std::unexpected(CompensateFailure{Tr::tr("the compensation was canceled; no program was written")});
    if (refused)
        return std::unexpected(failure(p.input, *refused));
    if (!read)
        return std::unexpected(CompensateFailure{read.error().toString()});
    const auto summary = compensator.finish();
    if (!summary)
        return std::unexpected(failure(p.input, summary.error()));
    if (cancel && cancel->load())
        return std::unexpected(CompensateFailure{Tr::tr("the compensation was canceled; no program was written")});
    // Nothing replaces the target before here: a refused path leaves no program.
    if (auto committed = writer.commit(); !committed)
        return std::unexpected(CompensateFailure{committed.error().toString()});
    CompensateResult result;
    result.summary = *summary;
    result.format = *format;
    result.feedGiven = read->feedGiven;
    result.seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    return result;
}

CompensateJob* makeCompensateJob(CompensateParams params, QObject* parent)
{
    auto* job = new CompensateJob(
        [params = std::move(params)](JobContext<JobProgress>& context) -> Result<CompensateResult> {
            const QString name = QFileInfo(params.input).fileName();
            context.report({0, 1000, Tr::tr("compensating %1").arg(name)});
            auto r = compensateProgram(
                params,
                [&](qint64 position, qint64 size) {
                    const int done = size > 0 ? static_cast<int>(1000 * position / size) : 0;
                    context.report({done, 1000, Tr::tr("compensating %1").arg(name)});
                },
                context.cancelFlag());
            if (!r)
                return std::unexpected(r.error().message);
            context.report({1000, 1000, Tr::tr("compensated %1").arg(name)});
            return std::move(*r);
        },
        JobBase::CancelPolicy::KeepCommitted, parent);
    job->setObjectName(QStringLiteral("compensateJob"));
    return job;
}

} // namespace hc::core
