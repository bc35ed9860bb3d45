#include "core/VerificationJob.h"

#include "core/Tr.h"

namespace hc::core {

VerificationJob* makeVerificationJob(VerificationJobParams params, QObject* parent)
{
    auto work = [params = std::move(params)](JobContext<JobProgress>& context) -> Result<VerificationResult> {
        context.report({0, 2, Tr::tr("circular test before compensation")});
        auto before = solver::simulateCircle(params.truth, nullptr, params.circle);
        if (!before)
            return std::unexpected(Tr::tr("circular test before compensation: %1")
                                       .arg(QString::fromStdString(before.error().message)));
        if (context.isCanceled())
            return std::unexpected(QString());
        context.report({1, 2, Tr::tr("circular test after compensation")});
        auto after = solver::simulateCircle(params.truth, &params.compensation, params.circle);
        if (!after)
            return std::unexpected(Tr::tr("circular test after compensation: %1")
                                       .arg(QString::fromStdString(after.error().message)));
        return VerificationResult{std::move(*before), std::move(*after)};
    };
    auto* job = new VerificationJob(std::move(work), parent);
    job->setObjectName(QStringLiteral("verificationJob"));
    return job;
}

} // namespace hc::core
