#include "storage/CalibrationLifecycle.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

QString stateName(CalibrationState state)
{
    switch (state) {
    case CalibrationState::Measured: return u"measured"_s;
    case CalibrationState::Identified: return u"identified"_s;
    case CalibrationState::CompensationExported: return u"compensation-exported"_s;
    case CalibrationState::Verified: return u"verified"_s;
    case CalibrationState::Rejected: return u"rejected"_s;
    }
    return {};
}

std::optional<CalibrationState> stateFromName(const QString& name)
{
    for (const auto s : {CalibrationState::Measured, CalibrationState::Identified, CalibrationState::CompensationExported,
                         CalibrationState::Verified, CalibrationState::Rejected})
        if (stateName(s) == name)
            return s;
    return std::nullopt;
}

QString eventName(CalibrationEvent event)
{
    switch (event) {
    case CalibrationEvent::CompensationExported: return u"export its compensation"_s;
    case CalibrationEvent::AfterTestLinked: return u"link a verification test to it"_s;
    case CalibrationEvent::Rejected: return u"reject it"_s;
    }
    return {};
}

std::expected<CalibrationState, QString> transition(qint64 calibrationId, CalibrationState from, CalibrationEvent event,
                                                    const QString& reason)
{
    using S = CalibrationState;
    const QString who = u"calibration %1"_s.arg(calibrationId);
    if (from == S::Measured)
        return std::unexpected(u"%1 is not identified yet: cannot %2"_s.arg(who, eventName(event)));
    if (from == S::Rejected)
        return std::unexpected(u"%1 was rejected: cannot %2 (calibrate the session again for a new calibration)"_s.arg(who, eventName(event)));
    switch (event) {
    case CalibrationEvent::CompensationExported:
        return from == S::Identified ? S::CompensationExported : from;
    case CalibrationEvent::AfterTestLinked:
        return S::Verified;
    case CalibrationEvent::Rejected:
        if (reason.trimmed().isEmpty())
            return std::unexpected(u"%1 is not rejected without a reason: say why"_s.arg(who));
        return S::Rejected;
    }
    return std::unexpected(u"%1: unknown event"_s.arg(who));
}

NextStep nextStep(CalibrationState state)
{
    switch (state) {
    case CalibrationState::Measured: return NextStep::Identify;
    case CalibrationState::Identified: return NextStep::ExportCompensation;
    case CalibrationState::CompensationExported: return NextStep::Verify;
    case CalibrationState::Verified:
    case CalibrationState::Rejected: return NextStep::Review;
    }
    return NextStep::Review;
}

} // namespace hc::storage
