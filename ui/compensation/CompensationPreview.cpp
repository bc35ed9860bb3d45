#include "ui/compensation/CompensationPreview.h"

#include <QCoreApplication>
#include "model/AxisProgram.h"
#include "model/Units.h"
#include "solver/CircularAnalysis.h"
#include "storage/ToolPathFile.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hc::ui {

namespace {

struct Pose {
    Eigen::Vector3d q, w;
};

/// Keeps every stride-th of a stream, at most 2·limit: when full, every other one is dropped
/// and the stride doubles -- evenly spread over any length in bounded memory.
class Thinning {
public:
    explicit Thinning(int limit) : m_limit(std::max(2, limit)) {}
    void add(const Pose& pose)
    {
        if (m_seen++ % m_stride == 0) {
            m_kept.push_back(pose);
            if (int(m_kept.size()) >= 2 * m_limit) {
                std::vector<Pose> half;
                half.reserve(m_kept.size() / 2 + 1);
                for (std::size_t i = 0; i < m_kept.size(); i += 2)
                    half.push_back(m_kept[i]);
                m_kept = std::move(half);
                m_stride *= 2;
            }
        }
    }
    const std::vector<Pose>& kept() const { return m_kept; }
    std::int64_t seen() const { return m_seen; }
    int stride() const { return m_stride; }

private:
    int m_limit;
    std::int64_t m_seen = 0;
    int m_stride = 1;
    std::vector<Pose> m_kept;
};

double rms(const std::vector<double>& v)
{
    double s = 0;
    for (double x : v)
        s += x * x;
    return v.empty() ? 0 : std::sqrt(s / double(v.size()));
}

} // namespace

core::Result<CompensationPreview> computeCompensationPreview(const CompensationPreviewParams& p, const std::function<void(int)>& onProgress,
                                                             const std::atomic_bool* cancel)
{
    const auto format = storage::detectToolPathFormat(p.input);
    if (!format)
        return std::unexpected(format.error().toString());
    Thinning thinning(p.maxPoints);
    bool canceled = false;
    const auto read = storage::readToolPath(
        p.input, *format,
        [&](const model::ToolPathItem& item) -> std::expected<void, storage::FileError> {
            if (cancel && cancel->load()) {
                canceled = true;
                return std::unexpected(storage::FileError{p.input, item.line, 0, QCoreApplication::translate("hc::ui::CompensationPreview", "canceled")});
            }
            if (item.kind == model::ToolPathItem::Kind::Point)
                thinning.add({p.frame.toFrameA(item.position), p.frame.approach(item.toolVector)});
            return {};
        },
        [&](qint64 position, qint64 size) {
            if (onProgress && size > 0)
                onProgress(int(500 * position / size));
        });
    if (canceled)
        return std::unexpected(QCoreApplication::translate("hc::ui::CompensationPreview", "canceled"));
    if (!read)
        return std::unexpected(read.error().toString());

    CompensationPreview r;
    r.onPrototype = p.truth.has_value();
    r.pathPoints = thinning.seen();
    r.stride = thinning.stride();
    r.axisMin.fill(std::numeric_limits<double>::infinity());
    r.axisMax.fill(-std::numeric_limits<double>::infinity());
    const model::Machine nominal{p.model.geometry, {}};
    const model::Machine truth{p.model.geometry, p.truth.value_or(model::ErrorParameters{})};
    std::vector<Eigen::Vector3d> reachedBefore, reachedAfter;
    std::optional<double> theta4Model, theta4Nominal;
    const auto& kept = thinning.kept();
    for (std::size_t i = 0; i < kept.size(); ++i) {
        if (cancel && cancel->load())
            return std::unexpected(QCoreApplication::translate("hc::ui::CompensationPreview", "canceled"));
        if (onProgress && i % 64 == 0)
            onProgress(500 + int(500 * i / kept.size()));
        const Pose& pose = kept[i];
        const auto onModel = model::compensatedInverseKinematics(p.model, pose.q, pose.w);
        const auto onNominal = model::compensatedInverseKinematics(nominal, pose.q, pose.w);
        if (!onModel || !onNominal) {
            ++r.skipped;
            continue;
        }
        const model::AxisValues axesModel = model::axisValues(*onModel, theta4Model);
        const model::AxisValues axesNominal = model::axisValues(*onNominal, theta4Nominal);
        theta4Model = axesModel[3];
        theta4Nominal = axesNominal[3];
        // The uncompensated program's axis words: on the prototype, or on the calibrated model.
        const auto before = model::toolPoseAtAxes(r.onPrototype ? truth : p.model, axesNominal);
        const auto after = r.onPrototype ? model::toolPoseAtAxes(truth, axesModel) : std::expected<model::ToolPose, model::ModelError>();
        if (!before || !after) {
            ++r.skipped;
            continue;
        }
        for (int a = 0; a < 5; ++a) {
            r.axisMin[a] = std::min(r.axisMin[a], axesModel[a]);
            r.axisMax[a] = std::max(r.axisMax[a], axesModel[a]);
        }
        r.tips.push_back(pose.q);
        r.beforeUm.push_back((before->q - pose.q).norm() / model::kMmPerUm);
        reachedBefore.push_back(before->q);
        if (r.onPrototype) {
            r.afterUm.push_back((after->q - pose.q).norm() / model::kMmPerUm);
            reachedAfter.push_back(after->q);
        }
    }
    if (r.tips.empty())
        return std::unexpected(QCoreApplication::translate("hc::ui::CompensationPreview", "no point of the path could be evaluated"));
    r.maxBeforeUm = *std::max_element(r.beforeUm.begin(), r.beforeUm.end());
    r.rmsBeforeUm = rms(r.beforeUm);
    if (r.tips.size() >= 3) {
        r.alignedBeforeUm = solver::alignRigidly(reachedBefore, r.tips).maxError / model::kMmPerUm;
        if (r.onPrototype)
            r.alignedAfterUm = solver::alignRigidly(reachedAfter, r.tips).maxError / model::kMmPerUm;
    }
    if (r.onPrototype) {
        r.maxAfterUm = *std::max_element(r.afterUm.begin(), r.afterUm.end());
        r.rmsAfterUm = rms(r.afterUm);
    }
    return r;
}

CompensationPreviewJob* makeCompensationPreviewJob(CompensationPreviewParams params, QObject* parent)
{
    auto* job = new CompensationPreviewJob([params = std::move(params)](core::JobContext<core::JobProgress>& context)
                                               -> core::Result<CompensationPreview> {
        const QString text = QCoreApplication::translate("hc::ui::CompensationPreview", "evaluating the path");
        context.report({0, 1000, text});
        return computeCompensationPreview(
            params, [&](int perMille) { context.report({perMille, 1000, text}); }, context.cancelFlag());
    },
                                           parent);
    job->setObjectName(QStringLiteral("compensationPreviewJob"));
    return job;
}

} // namespace hc::ui
