#include "ui/wizard/CalibrationState.h"

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

void CalibrationState::clearPlan()
{
    plan.reset();
    clearSession();
}

void CalibrationState::clearSession()
{
    session.reset();
    source = {};
    clearResults();
}

void CalibrationState::clearResults()
{
    summary.reset();
    verification.reset();
    measuredTests.clear();
    savedSessionId = savedCalibrationId = 0;
    ++resultsGeneration;
}

double CalibrationState::sessionBarLengthMm() const
{
    return session && session->nominalLength > 0 ? session->nominalLength : barLengthMm;
}

storage::SessionRecord CalibrationState::sessionRecord() const
{
    storage::SessionRecord record;
    record.profileId = profile.id;
    record.operatorName = operatorName;
    record.barLengthMm = sessionBarLengthMm();
    record.temperatureC = temperatureC;
    record.source = source;
    if (!session)
        return record;
    record.centre = session->centre;
    if (source.kind == storage::SessionSource::Kind::Imported) {
        // The file describes the session; the plan page had no part in it.
        record.planning.plan = u"imported"_s;
        record.planning.points = int(session->measurements.size());
        record.planning.radiusMm = record.barLengthMm;
        record.planning.tiltLimitDeg = 0;
    } else {
        record.planning.plan = planOptions.kind == solver::PlanKind::Optimal ? u"optimal"_s : u"paper"_s;
        record.planning.points = planOptions.points;
        record.planning.radiusMm = planOptions.radius;
        record.planning.tiltLimitDeg = planOptions.tiltLimitDeg;
    }
    for (const auto& m : session->measurements)
        record.rows.append({m, false, {}});
    return record;
}

} // namespace hc::ui
