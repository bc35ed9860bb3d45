#include "ui/wizard/CalibrationState.h"

#include <algorithm>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

void CalibrationState::clearPlan()
{
    plan.reset();
    predictedP95Um.reset();
    clearSession();
}

void CalibrationState::clearSession()
{
    session.reset();
    source = {};
    sessionFromFile = false;
    storedSessionId = 0;
    identification.excludedRows.clear(); // row numbers of the session that is gone
    excludedReasons.clear();
    clearResults();
}

void CalibrationState::clearResults()
{
    summary.reset();
    verification.reset();
    measuredTests.clear();
    savedSessionId = savedCalibrationId = 0;
    reopenedState.reset();
    storedTestCount = 0;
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
    record.clockOffsetSeconds = session->clockOffsetSeconds;
    if (sessionFromFile) {
        // The file describes the session; the plan page had no part in it.
        record.planning.plan = u"imported"_s;
        record.planning.points = int(session->measurements.size());
        record.planning.radiusMm = record.barLengthMm;
        record.planning.tiltLimitDeg = 0;
    } else {
        record.planning.plan = planOptions.kind == solver::PlanKind::Optimal ? u"optimal"_s
                               : planOptions.kind == solver::PlanKind::Task  ? u"task"_s
                                                                             : u"paper"_s;
        record.planning.points = planOptions.points;
        record.planning.radiusMm = planOptions.radius;
        record.planning.tiltLimitDeg = planOptions.tiltLimitDeg;
        // A plan kept across several bars: the bars its poses use.
        if (plan && plan->bars && plan->bars->multiBar) {
            std::vector<double> used(plan->barLengths);
            std::sort(used.begin(), used.end());
            used.erase(std::unique(used.begin(), used.end()), used.end());
            record.planning.barsMm = QList<double>(used.begin(), used.end());
        }
    }
    // Rows left out of the fit on the review page are stored as excluded, with why.
    const auto& excluded = identification.excludedRows;
    for (std::size_t i = 0; i < session->measurements.size(); ++i) {
        const bool out = std::find(excluded.begin(), excluded.end(), int(i) + 1) != excluded.end();
        const auto reason = excludedReasons.find(int(i) + 1);
        record.rows.append({session->measurements[i], out,
                            !out                            ? QString()
                            : reason != excludedReasons.end() ? reason->second
                                                              : u"inconsistent with the other poses; left out of the fit on review"_s});
    }
    return record;
}

} // namespace hc::ui
