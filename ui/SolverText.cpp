#include "ui/SolverText.h"

#include "model/Units.h"

#include <QLocale>
#include <QStringList>

#include <optional>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {


QString number(double value, char format, int precision)
{
    return QLocale().toString(value, format, precision);
}

QString stageName(int stage)
{
    return stage == 2 ? SolverText::tr("stage 2 (legs)") : SolverText::tr("stage 1 (serial chain and centre)");
}

QString rowList(const std::vector<int>& rows)
{
    QStringList list;
    for (const int row : rows)
        list << QString::number(row);
    if (list.size() < 2)
        return list.join(QString());
    const QString last = list.takeLast();
    return SolverText::tr("%1 and %2").arg(list.join(u", "_s), last);
}

QString unitText(model::ParameterUnit unit)
{
    return unit == model::ParameterUnit::Arcsec ? SolverText::tr("arcsec") : SolverText::tr("µm");
}

QString axisName(int axis)
{
    return QString(QChar(u"xyz"[axis]));
}

/// Why a stage failed, in the window's language: the known words of Ceres' termination (and of
/// the identification's own checks) translated, nullopt for any other.
std::optional<QString> knownFailureDetail(const QString& detail)
{
    struct Known {
        const char16_t* english; // the start of the message, after any "Terminating: "
        const char* text;
    };
    static const Known known[] = {
        {u"Maximum number of iterations reached", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the maximum number of iterations was reached")},
        {u"Maximum solver time reached", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the maximum solver time was reached")},
        {u"Function tolerance reached", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the cost no longer changes (function tolerance)")},
        {u"Gradient tolerance reached", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the gradient vanishes (gradient tolerance)")},
        {u"Parameter tolerance reached", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the steps no longer change the parameters (parameter tolerance)")},
        {u"Minimum trust region radius reached", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the trust region shrank to its minimum radius")},
        {u"Number of consecutive invalid steps", QT_TRANSLATE_NOOP("hc::ui::SolverText", "too many consecutive invalid steps")},
        {u"Residual and Jacobian evaluation failed", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the residuals or the Jacobian could not be evaluated")},
        {u"Linear solver failed", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the linear solver failed")},
        {u"User callback returned SOLVER_ABORT", QT_TRANSLATE_NOOP("hc::ui::SolverText", "stopped by the program")},
        {u"the model gives non-finite residuals for these measurements",
         QT_TRANSLATE_NOOP("hc::ui::SolverText", "the model gives non-finite residuals for these measurements (readings outside any real pose)")},
        {u"the Jacobian is zero", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the Jacobian is zero: the measurements carry no information")},
        {u"the solution gives non-finite residuals", QT_TRANSLATE_NOOP("hc::ui::SolverText", "the solution gives non-finite residuals")},
    };
    QString message = detail.trimmed();
    if (message.startsWith(u"Terminating: "_s))
        message = message.sliced(13);
    for (const Known& k : known)
        if (message.startsWith(QStringView(k.english)))
            return QCoreApplication::translate("hc::ui::SolverText", k.text);
    return std::nullopt;
}

} // namespace

QString terminationText(solver::Termination termination)
{
    using T = solver::Termination;
    switch (termination) {
    case T::Convergence:
        return SolverText::tr("converged");
    case T::NoConvergence:
        return SolverText::tr("iteration limit reached without convergence");
    case T::Failure:
        return SolverText::tr("solver failure");
    case T::UserSuccess:
        return SolverText::tr("stopped as converged");
    case T::UserFailure:
        return SolverText::tr("stopped without a result");
    case T::Cancelled:
        return SolverText::tr("cancelled");
    }
    return SolverText::tr("solver failure");
}

QString findingText(const solver::Finding& f, const solver::CalibrationSummary& summary)
{
    using Kind = solver::Finding::Kind;
    using Channel = solver::Finding::Channel;
    switch (f.kind) {
    case Kind::Summary: {
        QString out = SolverText::tr("stage 1: rank %1 of %2, residual RMS %3 µm")
                          .arg(summary.stage1.rank)
                          .arg(summary.stage1.parameters)
                          .arg(number(summary.stage1.residualRmsUm, 'g', 3));
        if (summary.stage2.termination)
            out += u"; "_s
                + SolverText::tr("stage 2: rank %1 of %2, residual RMS %3 µm")
                      .arg(summary.stage2.rank)
                      .arg(summary.stage2.parameters)
                      .arg(number(summary.stage2.residualRmsUm, 'g', 3));
        return out;
    }
    case Kind::Cancelled:
        return f.stage == 0 ? SolverText::tr("cancelled while looking for the inconsistent poses") : SolverText::tr("cancelled during stage %1").arg(f.stage);
    case Kind::StageFailed:
    {
        // Ceres' known words translated; any other stay as they are (a library's English), in
        // parentheses after a sentence of ours.
        const QString detail = QString::fromStdString(f.detail);
        if (const auto known = knownFailureDetail(detail))
            return SolverText::tr("%1 failed (%2): %3").arg(stageName(f.stage), terminationText(f.termination), *known);
        if (detail.trimmed().isEmpty())
            return SolverText::tr("%1 failed (%2)").arg(stageName(f.stage), terminationText(f.termination));
        return SolverText::tr("%1 failed (%2; the solver reports: %3)").arg(stageName(f.stage), terminationText(f.termination), detail.trimmed());
    }
    case Kind::Degenerate:
        return SolverText::tr("%1: the poses determine only %2 of the %3 parameter combinations they should (rank %2 of %4): the plan "
                      "is degenerate; spread the poses over the hemisphere and vary the tool tilt")
            .arg(stageName(f.stage))
            .arg(f.rank)
            .arg(f.expectedRank)
            .arg(f.parameters);
    case Kind::ResidualsHigh:
        return f.rows.empty() ? SolverText::tr("%1: residual RMS %2 µm is far above ball-bar noise: wrong bar length, wrong centre or misread rows")
                                    .arg(stageName(f.stage), number(f.magnitude, 'g', 3))
                              : SolverText::tr("%1: residual RMS %2 µm is far above ball-bar noise: wrong bar length, wrong centre or misread "
                                       "rows (suspect rows: %3)")
                                    .arg(stageName(f.stage), number(f.magnitude, 'g', 3), rowList(f.rows));
    case Kind::EstimateImplausible:
        return SolverText::tr("the fit gives %1 = %2 %3, beyond the ±%4 %3 of any kinematic error: wrong data, not a machine to compensate; "
                      "check the readings, the centre and the nominal geometry")
            .arg(QString::fromStdString(f.parameter), number(f.magnitude, 'g', 6), unitText(f.unit), number(f.limit, 'g', 6));
    case Kind::SigmaImplausible:
        return SolverText::tr("the data do not determine %1 (1σ = %2 %3, beyond ±%4 %3): check the readings and the plan")
            .arg(QString::fromStdString(f.parameter), number(f.magnitude, 'g', 6), unitText(f.unit), number(f.limit, 'g', 6));
    case Kind::CentreOff: {
        const QString found = u"(%1; %2; %3)"_s.arg(number(f.found.x(), 'f', 2), number(f.found.y(), 'f', 2), number(f.found.z(), 'f', 2));
        const QString nominal = u"(%1; %2; %3)"_s.arg(number(f.nominal.x(), 'f', 2), number(f.nominal.y(), 'f', 2), number(f.nominal.z(), 'f', 2));
        const QString by = f.axis >= 0 ? SolverText::tr("about %1 mm along %2").arg(number(f.magnitude, 'g', 3), axisName(f.axis))
                                       : SolverText::tr("about %1 mm (by %2, %3, %4 mm along x, y, z)")
                                             .arg(number(f.magnitude, 'g', 3), number(f.offset.x(), 'g', 3), number(f.offset.y(), 'g', 3),
                                                  number(f.offset.z(), 'g', 3));
        return SolverText::tr("the nominal centre looks wrong by %1: the poses put the ball-bar centre at %2 mm, not %3 mm; correct the "
                      "session's centre")
            .arg(by, found, nominal);
    }
    case Kind::InconsistentPose: {
        const QString amount = f.magnitude < 1000 ? SolverText::tr("%1 µm").arg(number(f.magnitude, 'g', 3))
                                                  : SolverText::tr("%1 mm").arg(number(f.magnitude * model::kMmPerUm, 'g', 3));
        if (f.channel == Channel::Both)
            return SolverText::tr("pose %1 is inconsistent with the others by %2; remove it or check its θ1, θ2 and t3 readings").arg(f.pose).arg(amount);
        if (f.channel == Channel::Actuators)
            return SolverText::tr("pose %1 is inconsistent with the others by %2 in the actuator readings; remove it or check its actuator "
                          "reading d%3")
                .arg(f.pose)
                .arg(amount)
                .arg(f.actuator + 1);
        return SolverText::tr("pose %1 is inconsistent with the others by %2 in the bar length; remove it or check its θ4 and θ5 readings "
                      "and the bar length")
            .arg(f.pose)
            .arg(amount);
    }
    case Kind::OptionInvalid:
        switch (f.option) {
        case solver::Finding::Option::MaxIterations:
            return SolverText::tr("invalid options: maximum iterations must be between 1 and 10000 (got %1)").arg(static_cast<int>(f.magnitude));
        case solver::Finding::Option::RankTolerance:
            return SolverText::tr("invalid options: rank tolerance must be in (0, 1) (got %1)").arg(number(f.magnitude, 'g', 6));
        case solver::Finding::Option::LossScale:
            return SolverText::tr("invalid options: robust loss scale must be positive (got %1 µm)").arg(number(f.magnitude, 'g', 6));
        case solver::Finding::Option::OutlierThreshold:
            return SolverText::tr("invalid options: outlier threshold must be positive");
        case solver::Finding::Option::LengthTolerance:
            return SolverText::tr("invalid options: length tolerance must be positive");
        }
        break;
    case Kind::RowNotInSession:
        return SolverText::tr("row %1 cannot be excluded: the session has rows 1 to %2").arg(f.pose).arg(f.count);
    case Kind::NoCentre:
        return SolverText::tr("the session has no valid nominal ball-bar centre");
    case Kind::TooFewPoses:
        return f.excluded > 0 ? SolverText::tr("%1 measurements (after excluding %2) are too few: one ball-bar centre identifies 18 "
                                               "parameters, so at least %3 poses are needed")
                                    .arg(f.count)
                                    .arg(f.excluded)
                                    .arg(f.minimum)
                              : SolverText::tr("%1 measurements are too few: one ball-bar centre identifies 18 parameters, so at least %2 "
                                               "poses are needed")
                                    .arg(f.count)
                                    .arg(f.minimum);
    case Kind::NotFinite:
        return SolverText::tr("measurement %1 holds a value that is not a finite number").arg(f.pose);
    case Kind::LengthNotPositive:
        return SolverText::tr("measurement %1: ball-bar length %2 mm is not positive").arg(f.pose).arg(number(f.magnitude, 'g', 6));
    case Kind::EncoderBeyondTurn:
        return SolverText::tr("measurement %1: encoder θ%2 reads %3°, beyond a full turn").arg(f.pose).arg(f.axis + 1).arg(number(f.magnitude, 'g', 6));
    case Kind::TravelUnreal:
        return SolverText::tr("measurement %1: central-leg reading t3 = %2 mm is not a real travel").arg(f.pose).arg(number(f.magnitude, 'g', 6));
    case Kind::ActuatorUnreal:
        return SolverText::tr("measurement %1: actuator d%2 reads %3 mm, not a real actuator length")
            .arg(f.pose)
            .arg(f.actuator + 1)
            .arg(number(f.magnitude, 'g', 6));
    case Kind::LengthOff:
        return (f.medianReference ? SolverText::tr("measurement %1: ball-bar length %2 mm is %3 mm from the median length %4 mm (more than "
                                                   "%5 mm): wrong bar or a misread")
                                  : SolverText::tr("measurement %1: ball-bar length %2 mm is %3 mm from the nominal bar length %4 mm (more "
                                                   "than %5 mm): wrong bar or a misread"))
            .arg(f.pose)
            .arg(number(f.magnitude, 'f', 6), number(f.magnitude - f.reference, 'f', 3), number(f.reference, 'f', 3), number(f.limit, 'g', 3));
    case Kind::DuplicatePose:
        return SolverText::tr("measurements %1 and %2 are the same pose (identical encoder readings)").arg(f.rows.at(0)).arg(f.rows.at(1));
    }
    return QString::fromStdString(f.detail);
}

QString summaryMessage(const solver::CalibrationSummary& summary)
{
    if (summary.findings.empty())
        return QString::fromStdString(summary.message);
    QStringList parts;
    for (const auto& f : summary.findings)
        parts << findingText(f, summary);
    return parts.join(u"; "_s);
}

} // namespace hc::ui
