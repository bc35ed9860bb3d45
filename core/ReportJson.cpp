#include "core/ReportJson.h"

#include "model/ErrorParameters.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QString>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::core {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// A stage never solved has no termination: "" in the report, as it always had.
QString terminationText(const std::optional<solver::Termination>& termination)
{
    if (!termination)
        return {};
    const std::string_view name = solver::terminationName(*termination);
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

/// NaN and infinity are not JSON: they are written as null.
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null); }

QJsonArray numbers(const std::vector<double>& v)
{
    QJsonArray a;
    for (const double x : v)
        a.append(number(x));
    return a;
}

QJsonObject named(const std::vector<std::string>& names, const std::vector<double>& values)
{
    QJsonObject o;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
        o.insert(qs(names[i]), number(values[i]));
    return o;
}

QJsonObject stageJson(const solver::StageReport& s)
{
    QJsonArray unidentifiable;
    for (const auto& combination : s.unidentifiable) {
        QJsonArray c;
        for (const auto& w : combination)
            c.append(QJsonObject{{u"name"_s, qs(w.name)}, {u"weight"_s, w.weight}});
        unidentifiable.append(c);
    }
    QJsonArray base;
    for (const auto& b : s.baseParameters)
        base.append(qs(b));
    QJsonArray correlations;
    for (const auto& c : s.strongCorrelations)
        correlations.append(QJsonObject{{u"a"_s, qs(c.a)}, {u"b"_s, qs(c.b)}, {u"rho"_s, c.coefficient}});
    QJsonArray outliers;
    for (const int o : s.outliers)
        outliers.append(o);
    return QJsonObject{
        {u"parameters"_s, s.parameters},
        {u"measurements"_s, s.measurements},
        {u"residual_count"_s, s.residuals},
        {u"rank"_s, s.rank},
        {u"rank_threshold"_s, number(s.rankThreshold)},
        {u"gap"_s, number(s.gap)},
        {u"singular_values"_s, numbers(s.singularValues)},
        {u"unidentifiable"_s, unidentifiable},
        {u"base_parameters"_s, base},
        {u"estimate"_s, named(s.names, s.estimate)},
        {u"sigma"_s, named(s.names, s.sigma)},
        {u"strong_correlations"_s, correlations},
        {u"residuals_um"_s, numbers(s.residualsUm)},
        {u"residual_rms_um"_s, number(s.residualRmsUm)},
        {u"sigma_hat_um"_s, number(s.sigmaHat)},
        {u"outliers"_s, outliers},
        {u"termination"_s, terminationText(s.termination)},
        {u"message"_s, qs(s.message)},
        {u"iterations"_s, s.iterations},
        {u"initial_cost_um2"_s, number(s.initialCostUm2)},
        {u"final_cost_um2"_s, number(s.finalCostUm2)},
        {u"solve_seconds"_s, s.solveSeconds},
        {u"solution"_s, u"minimum-norm: unidentifiable combinations held at zero (arcsec and µm weighted equally)"_s},
    };
}

std::string ss(const QJsonValue& v) { return v.toString().toStdString(); }

std::vector<double> doubles(const QJsonValue& v)
{
    std::vector<double> out;
    for (const QJsonValue& x : v.toArray())
        out.push_back(x.isNull() ? std::nan("") : x.toDouble());
    return out;
}

double numberOf(const QJsonValue& v) { return v.isNull() ? std::nan("") : v.toDouble(); }

/// The stage's {name: value} objects in the parameter catalogue's order (JSON objects sort their
/// keys); names the catalogue does not know keep their place at the end.
void readNamed(const QJsonObject& estimate, const QJsonObject& sigma, solver::StageReport& s)
{
    auto rank = [](const QString& name) { return model::parameterIndex(name.toStdString()).value_or(model::kParameterCount); };
    QStringList names = estimate.keys();
    std::stable_sort(names.begin(), names.end(), [&](const QString& a, const QString& b) { return rank(a) < rank(b); });
    for (const QString& name : names) {
        s.names.push_back(name.toStdString());
        s.estimate.push_back(numberOf(estimate.value(name)));
        s.sigma.push_back(sigma.contains(name) ? numberOf(sigma.value(name)) : std::nan(""));
    }
}

std::optional<solver::Termination> terminationFrom(const QString& text)
{
    using T = solver::Termination;
    for (const T t : {T::Convergence, T::NoConvergence, T::Failure, T::UserSuccess, T::UserFailure, T::Cancelled}) {
        const std::string_view name = solver::terminationName(t);
        if (text == QLatin1StringView(name.data(), qsizetype(name.size())))
            return t;
    }
    return std::nullopt;
}

solver::StageReport stageFrom(const QJsonObject& o)
{
    solver::StageReport s;
    s.parameters = o.value(u"parameters"_s).toInt();
    s.measurements = o.value(u"measurements"_s).toInt();
    s.residuals = o.value(u"residual_count"_s).toInt();
    s.rank = o.value(u"rank"_s).toInt();
    s.rankThreshold = numberOf(o.value(u"rank_threshold"_s));
    s.gap = numberOf(o.value(u"gap"_s));
    s.singularValues = doubles(o.value(u"singular_values"_s));
    for (const QJsonValue& combination : o.value(u"unidentifiable"_s).toArray()) {
        std::vector<solver::WeightedName> c;
        for (const QJsonValue& w : combination.toArray())
            c.push_back({ss(w.toObject().value(u"name"_s)), w.toObject().value(u"weight"_s).toDouble()});
        s.unidentifiable.push_back(std::move(c));
    }
    for (const QJsonValue& b : o.value(u"base_parameters"_s).toArray())
        s.baseParameters.push_back(ss(b));
    readNamed(o.value(u"estimate"_s).toObject(), o.value(u"sigma"_s).toObject(), s);
    for (const QJsonValue& c : o.value(u"strong_correlations"_s).toArray())
        s.strongCorrelations.push_back({ss(c.toObject().value(u"a"_s)), ss(c.toObject().value(u"b"_s)), c.toObject().value(u"rho"_s).toDouble()});
    s.residualsUm = doubles(o.value(u"residuals_um"_s));
    s.residualRmsUm = numberOf(o.value(u"residual_rms_um"_s));
    s.sigmaHat = numberOf(o.value(u"sigma_hat_um"_s));
    for (const QJsonValue& r : o.value(u"outliers"_s).toArray())
        s.outliers.push_back(r.toInt());
    s.termination = terminationFrom(o.value(u"termination"_s).toString());
    s.message = ss(o.value(u"message"_s));
    s.iterations = o.value(u"iterations"_s).toInt();
    s.initialCostUm2 = numberOf(o.value(u"initial_cost_um2"_s));
    s.finalCostUm2 = numberOf(o.value(u"final_cost_um2"_s));
    s.solveSeconds = o.value(u"solve_seconds"_s).toDouble();
    return s;
}

} // namespace

std::expected<solver::CalibrationSummary, QString> calibrationSummaryFromReportJson(const QByteArray& json)
{
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError || !document.isObject())
        return std::unexpected(u"the stored report is not a JSON object (%1)"_s.arg(error.errorString()));
    const QJsonObject o = document.object();
    solver::CalibrationSummary summary;
    summary.status = o.value(u"cancelled"_s).toBool(false) ? solver::CalibrationStatus::Cancelled
                     : o.value(u"ok"_s).toBool(true)        ? solver::CalibrationStatus::Ok
                                                            : solver::CalibrationStatus::Failed;
    summary.message = ss(o.value(u"message"_s));
    summary.stage1 = stageFrom(o.value(u"stage1"_s).toObject());
    if (o.contains(u"stage2"_s))
        summary.stage2 = stageFrom(o.value(u"stage2"_s).toObject());
    for (const QJsonValue& r : o.value(u"excluded_rows"_s).toArray())
        summary.excludedRows.push_back(r.toInt());
    return summary;
}

QJsonObject calibrationReportJson(const solver::CalibrationSummary& summary)
{
    QJsonObject o{{u"ok"_s, summary.ok()},
                  {u"cancelled"_s, summary.status == solver::CalibrationStatus::Cancelled},
                  {u"message"_s, qs(summary.message)},
                  {u"stage1"_s, stageJson(summary.stage1)}};
    if (summary.stage2.parameters > 0)
        o.insert(u"stage2"_s, stageJson(summary.stage2));
    // The rows left out of the fit, explicitly (session numbering, as reported).
    QJsonArray excluded;
    for (const int row : summary.excludedRows)
        excluded.append(row);
    o.insert(u"excluded_rows"_s, excluded);
    return o;
}

QJsonObject observabilityJson(const solver::ObservabilityIndices& i)
{
    return QJsonObject{{u"rank"_s, i.rank},       {u"O1"_s, number(i.O1)}, {u"O2"_s, number(i.O2)}, {u"O3"_s, number(i.O3)},
                       {u"O4"_s, number(i.O4)},   {u"O5"_s, number(i.O5)}, {u"singular_values"_s, numbers(i.singularValues)}};
}

QJsonObject circleJson(const solver::CircleSimulation& sim, const solver::CircleOptions& options)
{
    const solver::CircularAnalysis& a = sim.analysis;
    QJsonArray directions;
    for (const auto& d : a.directions)
        directions.append(QJsonObject{{u"direction"_s, QLatin1StringView(model::directionName(d.direction))},
                                      {u"samples"_s, d.samples},
                                      {u"span_deg"_s, d.spanDeg},
                                      {u"G_um"_s, d.G_um},
                                      {u"minimum_zone_G_um"_s, d.minimumZoneG_um},
                                      {u"F_max_um"_s, d.F_max_um},
                                      {u"F_min_um"_s, d.F_min_um},
                                      {u"centre_offset_um"_s, QJsonArray{d.centreOffsetUm.x(), d.centreOffsetUm.y()}}});
    QJsonObject o{{u"G_um"_s, a.G_um},
                  {u"G_bidirectional_um"_s, a.G_bidirectional_um},
                  {u"F_max_um"_s, a.F_max_um},
                  {u"F_min_um"_s, a.F_min_um},
                  {u"centre_offset_um"_s, QJsonArray{a.centreOffsetUm.x(), a.centreOffsetUm.y()}},
                  {u"raw_max_um"_s, sim.rawMaxUm},
                  {u"rigid_max_um"_s, sim.rigidMaxUm},
                  {u"minimum_zone_G_um"_s, a.minimumZoneG_um},
                  {u"hysteresis_um"_s, a.hysteresis_um},
                  {u"directions"_s, directions},
                  {u"radius_mm"_s, options.radius},
                  {u"plane"_s, QLatin1StringView(model::planeName(options.plane))},
                  {u"centre_mm"_s, QJsonArray{options.centre.x(), options.centre.y(), options.centre.z()}},
                  {u"points_per_direction"_s, options.points},
                  {u"samples"_s, a.samples},
                  {u"mode"_s, options.mode == solver::ServoMode::Actuators ? u"actuators"_s : u"central-leg"_s}};
    if (!sim.violations.empty()) {
        QJsonArray v;
        for (const auto& x : sim.violations)
            v.append(QJsonObject{{u"limit"_s, qs(x.limit)}, {u"value"_s, x.value}, {u"excess"_s, x.excess}});
        o.insert(u"violations"_s, v);
        o.insert(u"first_violation_deg"_s, sim.firstViolationDeg);
    }
    return o;
}

QJsonObject monteCarloJson(const solver::MonteCarloSummary& s)
{
    auto dist = [](const solver::Distribution& d) {
        return QJsonObject{{u"median"_s, number(d.median)}, {u"p95"_s, number(d.p95)}, {u"max"_s, number(d.max)}};
    };
    return QJsonObject{{u"runs"_s, s.runs},
                       {u"failures"_s, s.failures},
                       {u"cancelled"_s, s.cancelled},
                       {u"seconds"_s, s.seconds},
                       {u"G_before_um"_s, dist(s.gBefore)},
                       {u"G_after_um"_s, dist(s.gAfter)},
                       {u"rigid_before_um"_s, dist(s.rigidBefore)},
                       {u"rigid_after_um"_s, dist(s.rigidAfter)},
                       {u"plan_observability"_s, observabilityJson(s.planIndices)},
                       {u"message"_s, qs(s.message)}};
}

namespace {

QJsonValue optionalNumber(const std::optional<double>& v) { return v ? number(*v) : QJsonValue(QJsonValue::Null); }

/// `stem_unit`, `stem_sigma_unit` and, when null, `stem_reason`.
void insertFigure(QJsonObject& o, const QString& stem, const QString& unit, const solver::DiagnosticFigure& f)
{
    o.insert(stem + u'_' + unit, optionalNumber(f.value));
    o.insert(stem + u"_sigma_"_s + unit, optionalNumber(f.sigma));
    if (!f.value)
        o.insert(stem + u"_reason"_s, qs(f.reason));
}

/// A pair of figures as two arrays (value, sigma) and the reason of the first null one.
void insertFigurePair(QJsonObject& o, const QString& stem, const QString& unit, const std::array<solver::DiagnosticFigure, 2>& f)
{
    o.insert(stem + u'_' + unit, QJsonArray{optionalNumber(f[0].value), optionalNumber(f[1].value)});
    o.insert(stem + u"_sigma_"_s + unit, QJsonArray{optionalNumber(f[0].sigma), optionalNumber(f[1].sigma)});
    for (const auto& x : f)
        if (!x.value) {
            o.insert(stem + u"_reason"_s, qs(x.reason));
            break;
        }
}

} // namespace

QJsonObject diagnosticsJson(const solver::TraceDiagnostics& d, const model::CircularTrace& trace)
{
    const solver::PlaneDiagnostics& p = d.plane;
    QJsonObject plane;
    insertFigure(plane, u"radius_deviation"_s, u"um"_s, p.radiusDeviationUm);
    insertFigurePair(plane, u"centre_offset"_s, u"um"_s, p.centreOffsetUm);
    insertFigure(plane, u"squareness"_s, u"um_per_m"_s, p.squarenessUmPerM);
    insertFigure(plane, u"scale_mismatch"_s, u"um_per_m"_s, p.scaleMismatchUmPerM);
    insertFigurePair(plane, u"backlash"_s, u"um"_s, p.backlashUm);
    insertFigure(plane, u"servo_mismatch"_s, u"ms"_s, p.servoMismatchMs);
    // Without a feed the mismatch stays in µm (g itself).
    if (!p.servoMismatchMs.value) {
        plane.insert(u"servo_mismatch_um"_s, optionalNumber(p.servoMismatchUm.value));
        plane.insert(u"servo_mismatch_sigma_um"_s, optionalNumber(p.servoMismatchUm.sigma));
    }
    plane.insert(u"residual_rms_um"_s, QJsonObject{{u"S"_s, p.residualRmsSUm}, {u"D"_s, p.residualRmsDUm}});

    QJsonObject axes;
    for (const solver::AxisDiagnostics& a : d.axes) {
        QJsonObject o;
        insertFigure(o, u"backlash"_s, a.angle ? u"arcsec"_s : u"um"_s, a.backlash);
        insertFigure(o, u"lag"_s, u"ms"_s, a.lagMs);
        if (a.cyclicApplies)
            insertFigure(o, u"cyclic"_s, u"um"_s, a.cyclicUm);
        axes.insert(qs(a.name), o);
    }
    QJsonObject test{{u"plane"_s, QLatin1StringView(model::planeName(trace.plane))},
                     {u"radius_mm"_s, trace.radius},
                     {u"centre_mm"_s, QJsonArray{trace.centre.x(), trace.centre.y(), trace.centre.z()}},
                     {u"mode"_s, d.mode == solver::ServoMode::Actuators ? u"actuators"_s : u"central-leg"_s},
                     {u"samples"_s, static_cast<qint64>(trace.samples.size())},
                     {u"grid_angles"_s, static_cast<qint64>(d.gridDeg.size())},
                     {u"span_deg"_s, d.spanDeg},
                     {u"feed_mm_per_min"_s, optionalNumber(d.feedMmPerMin)},
                     {u"pitch_mm"_s, d.pitchMm},
                     {u"lag_relative_to"_s, qs(d.axes[static_cast<std::size_t>(d.lagReference)].name)}};
    return QJsonObject{{u"plane"_s, plane},
                       {u"axes"_s, axes},
                       {u"residual_rms_um"_s, QJsonObject{{u"S"_s, d.residualRmsSUm}, {u"D"_s, d.residualRmsDUm}}},
                       {u"test"_s, test}};
}

QJsonObject verdictJson(const solver::TestVerdict& v)
{
    QJsonArray figures;
    for (const solver::FigureVerdict& f : v.figures) {
        QJsonObject o{{u"figure"_s, qs(f.figure)}, {u"state"_s, QLatin1StringView(solver::verdictName(f.state))}, {u"limit"_s, f.limit}};
        if (f.value) {
            o.insert(u"value"_s, number(*f.value));
            o.insert(u"margin"_s, optionalNumber(f.margin));
        } else {
            o.insert(u"reason"_s, qs(f.reason));
        }
        figures.append(o);
    }
    return QJsonObject{{u"overall"_s, QLatin1StringView(solver::verdictName(v.overall))},
                       {u"smallest_margin"_s, optionalNumber(v.smallestMargin)},
                       {u"closest_figure"_s, v.closestFigure.empty() ? QJsonValue() : QJsonValue(qs(v.closestFigure))},
                       {u"figures"_s, figures}};
}

} // namespace hc::core
