// Reproduces ../shared/reference (README): identification ranks and residuals, compensation on
// fresh poses, and the circular tests before/after compensation.

#include "solver/CircularTest.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"
#include "storage/SessionFile.h"
#include "tests/TestData.h"

#include <Eigen/SVD>

#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

/// The report's spelling of how a stage ended ("(not solved)" when it never ran).
QString terminationOf(const solver::StageReport& stage)
{
    if (!stage.termination)
        return u"(not solved)"_s;
    const std::string_view name = solver::terminationName(*stage.termination);
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

} // namespace

class TestIdentification final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void ranksAndResiduals_data();
    void ranksAndResiduals();
    void noiseFreeEstimateIsProjectionOfTruth();
    void compensationOnFreshPoses_data();
    void compensationOnFreshPoses();
    void circleBeforeAndAfter_data();
    void circleBeforeAndAfter();
    void estimateDoesNotDependOnPoseOrder();
    void badSessionsAreRefused_data();
    void badSessionsAreRefused();
    void outlierIsFlagged();
    void misreadPoseIsNamed_data();
    void misreadPoseIsNamed();
    void twoMisreadPosesAreNamed();
    void wrongCentreIsNamed();
    void unknownExcludedRowIsRefused();
    void normalSessionsAreNeverFlagged();
    void degeneratePlanIsNotAResult();
    void sigmaHatIgnoresTheRobustLoss();
    void robustLossDownweightsOutlier();
    void cancelStopsTheSolve();
    void iterationLimitIsNotAResult();
    void progressIsReported();
    void terminationNamesAreTheReportSpelling();

private:
    model::Machine m_truth;
    model::MeasurementSession m_noiseFree, m_noisy;
    solver::CalibrationSummary m_fitNoiseFree, m_fitNoisy;
};

namespace {

model::MeasurementSession loadSession(const char* name)
{
    auto s = storage::readSessionFile(referencePath(name));
    if (!s)
        qFatal("%s", qPrintable(s.error().toString()));
    return *s;
}

/// Fresh poses, away from the calibration plan: a different seed of the optimal plan's pool.
std::vector<model::JointReadings> freshReadings()
{
    solver::PlanOptions o;
    o.kind = solver::PlanKind::Optimal;
    o.points = 40;
    o.candidates = 200;
    o.seed = 99;
    auto plan = solver::planMeasurements(model::MachineGeometry{}, o);
    if (!plan)
        qFatal("%s", plan.error().message.c_str());
    return plan->readings;
}

} // namespace

void TestIdentification::initTestCase()
{
    m_truth = paperTruth();
    m_noiseFree = loadSession("session-paper-32-noisefree.csv");
    m_noisy = loadSession("session-paper-32.csv");
    m_fitNoiseFree = solver::calibrate(m_truth.geometry, m_noiseFree);
    m_fitNoisy = solver::calibrate(m_truth.geometry, m_noisy);
    QVERIFY2(m_fitNoiseFree.ok(), m_fitNoiseFree.message.c_str());
    QVERIFY2(m_fitNoisy.ok(), m_fitNoisy.message.c_str());
}

void TestIdentification::ranksAndResiduals_data()
{
    QTest::addColumn<bool>("noisy");
    QTest::addColumn<double>("rms1Min");
    QTest::addColumn<double>("rms1Max");
    QTest::newRow("noise-free") << false << 0.0 << 1e-6;
    QTest::newRow("±0.5 µm") << true << 0.20 << 0.24; // reference 0.22 µm
}

void TestIdentification::ranksAndResiduals()
{
    QFETCH(bool, noisy);
    QFETCH(double, rms1Min);
    QFETCH(double, rms1Max);
    const solver::CalibrationSummary& fit = noisy ? m_fitNoisy : m_fitNoiseFree;
    QCOMPARE(fit.stage1.parameters, 26);
    QCOMPARE(fit.stage1.measurements, 32);
    QCOMPARE(fit.stage1.rank, 18);
    QCOMPARE(fit.stage2.parameters, 21);
    QCOMPARE(fit.stage2.rank, 20);
    QCOMPARE(fit.stage1.unidentifiable.size(), 8u);
    QCOMPARE(fit.stage2.unidentifiable.size(), 1u);
    QCOMPARE(fit.stage1.baseParameters.size(), 18u);
    QVERIFY2(fit.stage1.residualRmsUm >= rms1Min && fit.stage1.residualRmsUm <= rms1Max,
             qPrintable(u"stage-1 RMS %1 µm"_s.arg(fit.stage1.residualRmsUm)));
    QCOMPARE(terminationOf(fit.stage1), u"CONVERGENCE"_s);
    // A clear gap between the identifiable and the unidentifiable singular values.
    QVERIFY(fit.stage1.gap > 1e4);
    if (noisy) {
        for (int i = 0; i < model::kStage1Count; ++i)
            QVERIFY(fit.stage1.sigma[static_cast<std::size_t>(i)] > 0 || fit.stage1.estimate[static_cast<std::size_t>(i)] == 0);
        QVERIFY(fit.stage1.sigmaHat > 0.15 && fit.stage1.sigmaHat < 0.35);
    } else {
        QVERIFY(fit.stage2.residualRmsUm < 1e-4);
    }
}

void TestIdentification::noiseFreeEstimateIsProjectionOfTruth()
{
    // Conventions §3: on noise-free data the estimate is the orthogonal projection of the true
    // errors onto the identifiable subspace (up to the curvature of the gauge orbit, ~1e-2).
    const std::vector<model::JointReadings> readings = [&] {
        std::vector<model::JointReadings> r;
        for (const auto& m : m_noiseFree.measurements)
            r.push_back(m.readings());
        return r;
    }();
    // Scaled Jacobian at zero errors, as the planner computes it.
    const solver::ObservabilityIndices idx = solver::observability(m_truth.geometry, readings, m_noiseFree.centre);
    QCOMPARE(idx.rank, 18);
    Eigen::VectorXd truth(model::kStage1Count), estimate(model::kStage1Count);
    for (int i = 0; i < model::kStage1Count; ++i) {
        truth[i] = m_truth.errors.at(i);
        estimate[i] = m_fitNoiseFree.estimate.at(i);
    }
    // The difference truth − estimate must lie (almost) entirely in the unidentifiable subspace:
    // the estimate reproduces every length, and it is orthogonal to that subspace.
    Eigen::MatrixXd J(static_cast<Eigen::Index>(readings.size()), model::kStage1Count);
    {
        const model::Machine nominal{m_truth.geometry, {}};
        for (std::size_t k = 0; k < readings.size(); ++k) {
            const model::ToolPose p = model::forwardKinematics(nominal, readings[k]);
            const Eigen::Vector3d n = (p.q - m_noiseFree.centre).normalized();
            const auto Jp = model::serialParameterJacobian(nominal, readings[k]);
            J.row(static_cast<Eigen::Index>(k)).head<23>() = n.transpose() * Jp.topRows<3>() / model::kMmPerUm;
            J.row(static_cast<Eigen::Index>(k)).tail<3>() = -n.transpose();
        }
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const Eigen::MatrixXd VL = svd.matrixV().leftCols(18);
    const Eigen::VectorXd projection = VL * (VL.transpose() * truth);
    const double err = (estimate - projection).norm();
    QVERIFY2(err < 0.05 * projection.norm() && err < 1.0, qPrintable(u"|estimate − P·truth| = %1 (|P·truth| %2)"_s.arg(err).arg(projection.norm())));
    // And the part of the estimate outside the identifiable subspace is tiny.
    QVERIFY((estimate - VL * (VL.transpose() * estimate)).norm() < 1e-6);
}

void TestIdentification::compensationOnFreshPoses_data()
{
    QTest::addColumn<bool>("noisy");
    QTest::addColumn<double>("lengthRmsMax");
    QTest::addColumn<double>("actuatorRmsMax");
    QTest::newRow("noise-free") << false << 1e-6 << 1e-4;
    QTest::newRow("±0.5 µm") << true << 0.35 << 0.30; // reference 0.23 and 0.17 µm
}

void TestIdentification::compensationOnFreshPoses()
{
    QFETCH(bool, noisy);
    QFETCH(double, lengthRmsMax);
    QFETCH(double, actuatorRmsMax);
    const model::Machine identified{m_truth.geometry, (noisy ? m_fitNoisy : m_fitNoiseFree).estimate};
    const Eigen::Vector3d trueCentre =
        m_noiseFree.centre + model::kMmPerUm * Eigen::Vector3d(m_truth.errors.centre[0], m_truth.errors.centre[1], m_truth.errors.centre[2]);
    const Eigen::Vector3d modelCentre = m_noiseFree.centre + model::kMmPerUm * Eigen::Vector3d(identified.errors.centre[0],
                                                                                                identified.errors.centre[1],
                                                                                                identified.errors.centre[2]);
    double sumLength = 0, sumActuator = 0;
    int n = 0;
    for (const model::JointReadings& r : freshReadings()) {
        const double trueLength = (model::forwardKinematics(m_truth, r).q - trueCentre).norm();
        const double modelLength = (model::forwardKinematics(identified, r).q - modelCentre).norm();
        sumLength += std::pow((modelLength - trueLength) / model::kMmPerUm, 2);
        const Eigen::Vector3d da = model::actuatorReadings(identified, r) - model::actuatorReadings(m_truth, r);
        sumActuator += (da / model::kMmPerUm).squaredNorm() / 3.0;
        ++n;
    }
    const double lengthRms = std::sqrt(sumLength / n), actuatorRms = std::sqrt(sumActuator / n);
    qInfo("fresh poses: length RMS %.3g µm, actuator RMS %.3g µm", lengthRms, actuatorRms);
    QVERIFY2(lengthRms < lengthRmsMax, qPrintable(u"length RMS %1 µm"_s.arg(lengthRms)));
    QVERIFY2(actuatorRms < actuatorRmsMax, qPrintable(u"actuator RMS %1 µm"_s.arg(actuatorRms)));
}

void TestIdentification::circleBeforeAndAfter_data()
{
    QTest::addColumn<int>("model"); // 0 none, 1 noise-free fit, 2 noisy fit
    QTest::addColumn<bool>("centralLeg");
    QTest::addColumn<double>("G");
    QTest::addColumn<double>("rigid");
    QTest::addColumn<double>("raw");
    QTest::addColumn<double>("tolerance"); // relative, or absolute µm below 0.01
    // ../shared/reference/README.md, 150 mm XY circle through (0, 0, 1550), tool vertical.
    QTest::newRow("before, actuators") << 0 << false << 4.27 << 41.7 << 241.8 << 0.03;
    QTest::newRow("after noise-free, actuators") << 1 << false << 0.0 << 0.0 << 27.9 << 0.03;
    QTest::newRow("after ±0.5 µm, actuators") << 2 << false << 0.59 << 0.46 << 27.4 << 0.15;
    QTest::newRow("before, central leg") << 0 << true << 26.4 << 52.7 << 368.3 << 0.03;
    QTest::newRow("after ±0.5 µm, central leg") << 2 << true << 0.33 << 0.36 << 27.0 << 0.15;
}

void TestIdentification::circleBeforeAndAfter()
{
    QFETCH(int, model);
    QFETCH(bool, centralLeg);
    QFETCH(double, G);
    QFETCH(double, rigid);
    QFETCH(double, raw);
    QFETCH(double, tolerance);
    solver::CircleOptions o;
    o.mode = centralLeg ? solver::ServoMode::CentralLeg : solver::ServoMode::Actuators;
    const model::Machine identified{m_truth.geometry, (model == 1 ? m_fitNoiseFree : m_fitNoisy).estimate};
    const auto sim = solver::simulateCircle(m_truth, model == 0 ? nullptr : &identified, o);
    QVERIFY2(sim.has_value(), sim ? "" : sim.error().message.c_str());
    qInfo("G %.4f µm, G(b) %.4f µm, rigid %.4f µm, raw %.4f µm", sim->analysis.G_um, sim->analysis.G_bidirectional_um,
          sim->rigidMaxUm, sim->rawMaxUm);
    auto near = [&](double value, double expected) {
        return expected == 0 ? value < 0.001 : std::abs(value - expected) <= tolerance * expected + 0.02;
    };
    QVERIFY2(near(sim->analysis.G_um, G), qPrintable(u"G %1 µm, reference %2"_s.arg(sim->analysis.G_um).arg(G)));
    QVERIFY2(near(sim->rigidMaxUm, rigid), qPrintable(u"rigid %1 µm, reference %2"_s.arg(sim->rigidMaxUm).arg(rigid)));
    QVERIFY2(near(sim->rawMaxUm, raw), qPrintable(u"raw %1 µm, reference %2"_s.arg(sim->rawMaxUm).arg(raw)));
    if (model == 2) { // acceptance: ≤ 1.0 µm after compensation on the ±0.5 µm session
        QVERIFY(sim->analysis.G_um <= 1.0);
        QVERIFY(sim->rigidMaxUm <= 1.0);
    }
}

void TestIdentification::estimateDoesNotDependOnPoseOrder()
{
    model::MeasurementSession reversed = m_noisy;
    std::reverse(reversed.measurements.begin(), reversed.measurements.end());
    const auto fit = solver::calibrate(m_truth.geometry, reversed);
    QVERIFY(fit.ok());
    for (int i = 0; i < model::kParameterCount; ++i)
        QVERIFY2(std::abs(fit.estimate.at(i) - m_fitNoisy.estimate.at(i)) < 1e-4,
                 qPrintable(u"%1: %2 vs %3"_s.arg(QLatin1StringView(model::parameterCatalogue()[static_cast<std::size_t>(i)].name.data()))
                                .arg(fit.estimate.at(i))
                                .arg(m_fitNoisy.estimate.at(i))));
}

void TestIdentification::badSessionsAreRefused_data()
{
    // The refusals are findings (data); their English is the CLI's message, byte for byte as it
    // was when the check returned text.
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("expected");
    QTest::addColumn<int>("finding");
    using K = solver::Finding::Kind;
    QTest::newRow("too few") << 0 << u"12 measurements are too few: one ball-bar centre identifies 18 parameters, so at least 19 poses are needed"_s
                             << int(K::TooFewPoses);
    QTest::newRow("NaN") << 1 << u"measurement 6 holds a value that is not a finite number"_s << int(K::NotFinite);
    QTest::newRow("wrong bar") << 2
                               << u"measurement 8: ball-bar length 300.000000 mm is 150.000 mm from the nominal bar length 150.000 mm "
                                  "(more than 5 mm): wrong bar or a misread"_s
                               << int(K::LengthOff);
    QTest::newRow("duplicate") << 3 << u"measurements 4 and 10 are the same pose (identical encoder readings)"_s << int(K::DuplicatePose);
    QTest::newRow("no centre") << 4 << u"the session has no valid nominal ball-bar centre"_s << int(K::NoCentre);
    QTest::newRow("huge t3") << 5 << u"measurement 3: central-leg reading t3 = 1e+200 mm is not a real travel"_s << int(K::TravelUnreal);
    QTest::newRow("actuator 1e6") << 6 << u"measurement 3: actuator d1 reads 1e+06 mm, not a real actuator length"_s << int(K::ActuatorUnreal);
    QTest::newRow("angle beyond a turn") << 7 << u"measurement 3: encoder θ4 reads 400°, beyond a full turn"_s << int(K::EncoderBeyondTurn);
    QTest::newRow("negative length") << 8 << u"measurement 2: ball-bar length -1 mm is not positive"_s << int(K::LengthNotPositive);
    QTest::newRow("median length") << 9
                                   << u"measurement 8: ball-bar length 300.000000 mm is 150.000 mm from the median length 150.000 mm "
                                      "(more than 5 mm): wrong bar or a misread"_s
                                   << int(K::LengthOff);
    QTest::newRow("iterations") << 10 << u"invalid options: maximum iterations must be between 1 and 10000 (got 0)"_s << int(K::OptionInvalid);
    QTest::newRow("rank tolerance") << 11 << u"invalid options: rank tolerance must be in (0, 1) (got 1.5)"_s << int(K::OptionInvalid);
    QTest::newRow("loss scale") << 12 << u"invalid options: robust loss scale must be positive (got -2.5 µm)"_s << int(K::OptionInvalid);
    QTest::newRow("outlier threshold") << 13 << u"invalid options: outlier threshold must be positive"_s << int(K::OptionInvalid);
    QTest::newRow("length tolerance") << 14 << u"invalid options: length tolerance must be positive"_s << int(K::OptionInvalid);
    QTest::newRow("exclude 99") << 15 << u"row 99 cannot be excluded: the session has rows 1 to 32"_s << int(K::RowNotInSession);
    QTest::newRow("exclude 14") << 16
                                << u"18 measurements (after excluding 14) are too few: one ball-bar centre identifies 18 parameters, so at "
                                   "least 19 poses are needed"_s
                                << int(K::TooFewPoses);
}

void TestIdentification::badSessionsAreRefused()
{
    QFETCH(int, kind);
    QFETCH(QString, expected);
    QFETCH(int, finding);
    model::MeasurementSession s = m_noisy;
    s.nominalLength = 150;
    solver::IdentificationOptions o;
    switch (kind) {
    case 0:
        s.measurements.resize(12);
        break;
    case 1:
        s.measurements[5].actuators[1] = std::numeric_limits<double>::quiet_NaN();
        break;
    case 2:
        s.measurements[7].length = 300.0;
        break;
    case 3:
        s.measurements[9] = s.measurements[3];
        break;
    case 4:
        s.centre = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
        break;
    case 5:
        s.measurements[2].encodersDeg[2] = 1e200;
        break;
    case 6:
        s.measurements[2].actuators[0] = 1e6;
        break;
    case 7:
        s.measurements[2].encodersDeg[3] = 400;
        break;
    case 8:
        s.measurements[1].length = -1;
        break;
    case 9:
        s.nominalLength = 0; // the median length is the reference
        s.measurements[7].length = 300.0;
        for (auto& m : s.measurements)
            if (m.length < 200)
                m.length = 150.0;
        break;
    case 10:
        o.maxIterations = 0;
        break;
    case 11:
        o.rankTolerance = 1.5;
        break;
    case 12:
        o.loss = solver::RobustLoss::Huber;
        o.lossScaleUm = -2.5;
        break;
    case 13:
        o.outlierSigmas = 0;
        break;
    case 14:
        o.maxLengthDeviationMm = -1;
        break;
    case 15:
        o.excludedRows = {99};
        break;
    case 16:
        o.excludedRows = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};
        break;
    }
    const auto fit = solver::calibrate(m_truth.geometry, s, o);
    QVERIFY(!fit.ok());
    QVERIFY(fit.status == solver::CalibrationStatus::InputRejected);
    QCOMPARE(terminationOf(fit.stage1), u"(not solved)"_s);
    QCOMPARE(QString::fromStdString(fit.message), expected);
    QCOMPARE(fit.findings.size(), std::size_t(1));
    QCOMPARE(int(fit.findings.front().kind), finding);
    QVERIFY(fit.findings.front().refusesInput());
    QCOMPARE(QString::fromStdString(solver::describe(fit.findings.front())), expected);
    // The separate checks say the same: options.validate() without "invalid options: ", and
    // validateSession / checkSession for the rest.
    if (finding == int(solver::Finding::Kind::OptionInvalid)) {
        QCOMPARE(u"invalid options: "_s + QString::fromStdString(o.validate()), expected);
        QVERIFY(o.check().has_value());
    } else {
        QVERIFY(o.validate().empty());
        QCOMPARE(QString::fromStdString(solver::validateSession(s, o)), expected);
        QVERIFY(solver::checkSession(s, o)->kind == fit.findings.front().kind);
    }
}

void TestIdentification::outlierIsFlagged()
{
    // A 2 µm misread explains nothing the others cannot: still a result.
    model::MeasurementSession s = m_noisy;
    s.measurements[11].length += 0.002;
    const auto small = solver::calibrate(m_truth.geometry, s);
    QVERIFY2(small.ok(), small.message.c_str());
    // A 10 µm misread pulls the whole fit (RMS ×6): not a result, and the row is named.
    s = m_noisy;
    s.measurements[11].length += 0.010;
    const auto fit = solver::calibrate(m_truth.geometry, s);
    QVERIFY(fit.status == solver::CalibrationStatus::Implausible);
    QVERIFY2(std::find(fit.stage1.outliers.begin(), fit.stage1.outliers.end(), 12) != fit.stage1.outliers.end(),
             "row 12 should be flagged");
    QCOMPARE(fit.suspectRows, std::vector<int>{12});
    QVERIFY2(QString::fromStdString(fit.message).startsWith(u"pose 12 is inconsistent with the others by 1"_s), fit.message.c_str());
}

namespace {

/// P·truth: the true stage-1 errors projected on what the poses of `s` can identify (the
/// scaled Jacobian at zero errors, as the planner computes it).
Eigen::VectorXd identifiablePart(const model::Machine& truth, const model::MeasurementSession& s, const std::vector<int>& excluded)
{
    std::vector<model::JointReadings> readings;
    for (std::size_t k = 0; k < s.measurements.size(); ++k)
        if (std::find(excluded.begin(), excluded.end(), static_cast<int>(k) + 1) == excluded.end())
            readings.push_back(s.measurements[k].readings());
    Eigen::MatrixXd J(static_cast<Eigen::Index>(readings.size()), model::kStage1Count);
    const model::Machine nominal{truth.geometry, {}};
    for (std::size_t k = 0; k < readings.size(); ++k) {
        const model::ToolPose p = model::forwardKinematics(nominal, readings[k]);
        const Eigen::Vector3d n = (p.q - s.centre).normalized();
        const auto Jp = model::serialParameterJacobian(nominal, readings[k]);
        J.row(static_cast<Eigen::Index>(k)).head<23>() = n.transpose() * Jp.topRows<3>() / model::kMmPerUm;
        J.row(static_cast<Eigen::Index>(k)).tail<3>() = -n.transpose();
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const Eigen::MatrixXd VL = svd.matrixV().leftCols(18);
    Eigen::VectorXd t(model::kStage1Count);
    for (int i = 0; i < model::kStage1Count; ++i)
        t[i] = truth.errors.at(i);
    return VL * (VL.transpose() * t);
}

/// A written model reads back with the application's own reader.
bool readsBack(const solver::CalibrationSummary& fit)
{
    storage::ParameterFileContent c;
    c.values = fit.estimate;
    c.uncertainty = fit.sigma;
    return storage::parseParameters(storage::formatParameters(c), u"M.json"_s).has_value();
}

} // namespace

void TestIdentification::misreadPoseIsNamed_data()
{
    QTest::addColumn<int>("column"); // 0..4 encoders, 5..7 actuators, 8 length
    QTest::addColumn<double>("change");
    QTest::addColumn<bool>("scale");
    QTest::addColumn<QString>("check");
    QTest::newRow("θ5 +2°") << 4 << 2.0 << false << u"θ4 and θ5"_s;
    QTest::newRow("θ5 +0.01°") << 4 << 0.01 << false << u"θ4 and θ5"_s;
    QTest::newRow("θ1 dropped digits") << 0 << 0.01 << true << u"θ1, θ2 and t3"_s;
    QTest::newRow("t3 +1 mm") << 2 << 1.0 << false << u"θ1, θ2 and t3"_s;
    QTest::newRow("t3 dropped digit") << 2 << 0.1 << true << u"θ1, θ2 and t3"_s;
    QTest::newRow("d2 +50 µm") << 6 << 0.05 << false << u"actuator reading d2"_s;
    QTest::newRow("length +50 µm") << 8 << 0.05 << false << u"θ4 and θ5 readings and the bar length"_s;
}

void TestIdentification::misreadPoseIsNamed()
{
    QFETCH(int, column);
    QFETCH(double, change);
    QFETCH(bool, scale);
    QFETCH(QString, check);
    model::MeasurementSession s = m_noisy;
    model::Measurement& m = s.measurements[26];
    double& value = column < 5 ? m.encodersDeg[column] : column < 8 ? m.actuators[column - 5] : m.length;
    value = scale ? value * change : value + change;
    const auto before = solver::calibrate(m_truth.geometry, s);
    QVERIFY2(before.status == solver::CalibrationStatus::Implausible, before.message.c_str());
    QCOMPARE(before.suspectRows, std::vector<int>{27});
    const QString message = QString::fromStdString(before.message);
    QVERIFY2(message.startsWith(u"pose 27 is inconsistent with the others by "_s), qPrintable(message));
    QVERIFY2(message.contains(check), qPrintable(message));
    QVERIFY2(!message.contains(u'\n'), "one line");

    // Refit without it, explicitly: plausible, and close to what the truth lets the poses see.
    solver::IdentificationOptions o;
    o.excludedRows = {27};
    const auto after = solver::calibrate(m_truth.geometry, s, o);
    QVERIFY2(after.ok(), after.message.c_str());
    QCOMPARE(after.excludedRows, std::vector<int>{27});
    QCOMPARE(after.stage1.measurements, 31);
    QVERIFY(after.suspectRows.empty());
    QVERIFY(readsBack(after));
    const Eigen::VectorXd projection = identifiablePart(m_truth, s, {27});
    Eigen::VectorXd estimate(model::kStage1Count);
    for (int i = 0; i < model::kStage1Count; ++i)
        estimate[i] = after.estimate.at(i);
    const double err = (estimate - projection).norm();
    QVERIFY2(err < 0.1 * projection.norm(), qPrintable(u"|estimate − P·truth| = %1 (|P·truth| %2)"_s.arg(err).arg(projection.norm())));
    QVERIFY2(after.stage1.residualRmsUm < 0.3, qPrintable(u"RMS %1 µm"_s.arg(after.stage1.residualRmsUm)));
}

void TestIdentification::twoMisreadPosesAreNamed()
{
    model::MeasurementSession s = m_noisy;
    s.measurements[26].encodersDeg[4] += 2.0;
    s.measurements[9].encodersDeg[2] += 1.0;
    const auto fit = solver::calibrate(m_truth.geometry, s);
    QVERIFY2(fit.status == solver::CalibrationStatus::Implausible, fit.message.c_str());
    QCOMPARE(fit.suspectRows, (std::vector<int>{10, 27}));
    QVERIFY2(QString::fromStdString(fit.message).startsWith(u"pose 10 is inconsistent"_s), fit.message.c_str());
    solver::IdentificationOptions o;
    o.excludedRows = {27, 10};
    const auto after = solver::calibrate(m_truth.geometry, s, o);
    QVERIFY2(after.ok(), after.message.c_str());
    QCOMPARE(after.excludedRows, (std::vector<int>{10, 27}));
}

void TestIdentification::wrongCentreIsNamed()
{
    model::MeasurementSession s = m_noisy;
    s.centre.z() += 50.0;
    const auto fit = solver::calibrate(m_truth.geometry, s);
    QVERIFY(fit.status == solver::CalibrationStatus::Implausible);
    QVERIFY2(QString::fromStdString(fit.message).startsWith(u"the nominal centre looks wrong by about 50 mm along z"_s), fit.message.c_str());
    QVERIFY(fit.suspectRows.empty());
    // 2 mm off sideways: within a plausible centre error, a result (the centre offset absorbs it).
    s = m_noisy;
    s.centre.x() += 2.0;
    const auto small = solver::calibrate(m_truth.geometry, s);
    QVERIFY2(small.ok(), small.message.c_str());
    QVERIFY(readsBack(small));
}

void TestIdentification::unknownExcludedRowIsRefused()
{
    solver::IdentificationOptions o;
    o.excludedRows = {33};
    const auto fit = solver::calibrate(m_truth.geometry, m_noisy, o);
    QVERIFY(fit.status == solver::CalibrationStatus::InputRejected);
    QVERIFY2(QString::fromStdString(fit.message).contains(u"row 33"_s), fit.message.c_str());
    o.excludedRows = {0};
    QVERIFY(solver::calibrate(m_truth.geometry, m_noisy, o).status == solver::CalibrationStatus::InputRejected);
    // Excluded rows are not checked: a garbage row left out does not refuse the session.
    model::MeasurementSession s = m_noisy;
    s.measurements[4].length = -1;
    o.excludedRows = {5};
    const auto fit2 = solver::calibrate(m_truth.geometry, s, o);
    QVERIFY2(fit2.ok(), fit2.message.c_str());
    // Rows are named by their session number.
    s.measurements[9].encodersDeg[3] = 400;
    const auto fit3 = solver::calibrate(m_truth.geometry, s, o);
    QVERIFY2(QString::fromStdString(fit3.message).startsWith(u"measurement 10:"_s), fit3.message.c_str());
}

void TestIdentification::normalSessionsAreNeverFlagged()
{
    // Random prototypes within ±25 arcsec / µm on the paper's plan with ±0.5 µm noise: every fit
    // is a result, and its model reads back.
    solver::PlanOptions planOptions;
    const auto plan = solver::planMeasurements(model::MachineGeometry{}, planOptions);
    QVERIFY(plan.has_value());
    int flagged = 0;
    QStringList why;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        std::mt19937_64 rng(seed);
        const model::Machine truth{model::MachineGeometry{}, solver::randomErrors(rng)};
        solver::SimulationOptions sim;
        sim.seed = seed * 7919;
        const auto session = solver::simulateSession(truth, planOptions.centre, plan->poses, sim);
        QVERIFY2(session.has_value(), session ? "" : session.error().message.c_str());
        solver::IdentificationOptions o;
        o.computeUncertainty = seed % 10 == 0; // the 1σ of some, for the read-back
        const auto fit = solver::calibrate(truth.geometry, *session, o);
        if (!fit.ok() || !readsBack(fit)) {
            ++flagged;
            why << u"seed %1: %2"_s.arg(seed).arg(QString::fromStdString(fit.message));
        }
    }
    QVERIFY2(flagged == 0, qPrintable(why.join(u"\n"_s)));
}

void TestIdentification::degeneratePlanIsNotAResult()
{
    // Poses on a 1 mm circle at the top of the sphere, tool vertical: the data determine little.
    std::vector<solver::TargetPose> plan;
    for (int k = 0; k < 24; ++k) {
        const double a = 2 * std::numbers::pi * k / 24;
        plan.push_back({Eigen::Vector3d(std::cos(a), std::sin(a), 1500 + std::sqrt(150.0 * 150.0 - 1.0)), Eigen::Vector3d(0, 0, 1)});
    }
    solver::SimulationOptions o;
    o.noise.ballbarUm = 0;
    o.noise.actuatorUm = 0;
    auto session = solver::simulateSession(m_truth, {0, 0, 1500}, plan, o);
    QVERIFY(session.has_value());
    const auto fit = solver::calibrate(m_truth.geometry, *session);
    QVERIFY(!fit.ok());
    QVERIFY(fit.status == solver::CalibrationStatus::Failed);
    QVERIFY2(QString::fromStdString(fit.message).contains(u"degenerate"_s), fit.message.c_str());
    QVERIFY(fit.stage1.rank < 18);
}

void TestIdentification::sigmaHatIgnoresTheRobustLoss()
{
    model::MeasurementSession s = m_noisy;
    s.measurements[11].length += 0.010;
    solver::IdentificationOptions o;
    o.loss = solver::RobustLoss::Huber;
    const auto fit = solver::calibrate(m_truth.geometry, s, o);
    QVERIFY(fit.ok());
    double sum = 0;
    for (const double r : fit.stage1.residualsUm)
        sum += r * r;
    const double expected = std::sqrt(sum / (fit.stage1.residuals - fit.stage1.rank));
    QVERIFY2(std::abs(fit.stage1.sigmaHat - expected) < 1e-9 * expected,
             qPrintable(u"σ̂ %1, Σr²/(m−L) gives %2"_s.arg(fit.stage1.sigmaHat).arg(expected)));
    // No rounding-level residual is ever an outlier.
    const auto clean = solver::calibrate(m_truth.geometry, m_noiseFree);
    QVERIFY(clean.stage1.outliers.empty());
    QVERIFY(clean.stage2.outliers.empty());
}

void TestIdentification::robustLossDownweightsOutlier()
{
    model::MeasurementSession s = m_noisy;
    s.measurements[11].length += 0.010;
    solver::IdentificationOptions o;
    o.loss = solver::RobustLoss::Cauchy;
    o.lossScaleUm = 0.5;
    const auto robust = solver::calibrate(m_truth.geometry, s, o);
    const auto plain = solver::calibrate(m_truth.geometry, s);
    QVERIFY2(robust.ok(), robust.message.c_str());
    QVERIFY(plain.status == solver::CalibrationStatus::Implausible); // the plain fit follows the misread
    double dRobust = 0, dPlain = 0;
    for (int i = 0; i < model::kStage1Count; ++i) {
        dRobust += std::pow(robust.estimate.at(i) - m_fitNoisy.estimate.at(i), 2);
        dPlain += std::pow(plain.estimate.at(i) - m_fitNoisy.estimate.at(i), 2);
    }
    QVERIFY2(dRobust < 0.25 * dPlain, qPrintable(u"robust %1, plain %2"_s.arg(std::sqrt(dRobust)).arg(std::sqrt(dPlain))));
    QVERIFY(std::find(robust.stage1.outliers.begin(), robust.stage1.outliers.end(), 12) != robust.stage1.outliers.end());
}

void TestIdentification::cancelStopsTheSolve()
{
    std::atomic_bool cancel{true};
    solver::IdentificationOptions o;
    o.cancel = &cancel;
    const auto fit = solver::calibrate(m_truth.geometry, m_noisy, o);
    QVERIFY(!fit.ok());
    QVERIFY(fit.status == solver::CalibrationStatus::Cancelled);
    QCOMPARE(terminationOf(fit.stage1), u"CANCELLED"_s);
}

void TestIdentification::iterationLimitIsNotAResult()
{
    solver::IdentificationOptions o;
    o.maxIterations = 1;
    const auto fit = solver::calibrate(m_truth.geometry, m_noisy, o);
    QVERIFY(!fit.ok());
    QCOMPARE(terminationOf(fit.stage1), u"NO_CONVERGENCE"_s);
    QVERIFY2(QString::fromStdString(fit.message).contains(u"stage 1"_s), fit.message.c_str());
    o.maxIterations = 0;
    QVERIFY(QString::fromStdString(solver::calibrate(m_truth.geometry, m_noisy, o).message).contains(u"invalid options"_s));
}

void TestIdentification::progressIsReported()
{
    int calls1 = 0, calls2 = 0;
    double lastCost = 1e300;
    bool decreasing = true;
    solver::IdentificationOptions o;
    o.progress = [&](const solver::IterationProgress& p) {
        (p.stage == 1 ? calls1 : calls2)++;
        if (p.stage == 1) {
            decreasing = decreasing && p.cost <= lastCost * (1 + 1e-8); // cost is known to ~1e-9
            lastCost = p.cost;
        }
    };
    const auto fit = solver::calibrate(m_truth.geometry, m_noisy, o);
    QVERIFY(fit.ok());
    QVERIFY(calls1 >= 2);
    QVERIFY(calls2 >= 2);
    QVERIFY(decreasing);
}

void TestIdentification::terminationNamesAreTheReportSpelling()
{
    // The calibrate report (conventions §5) spells Ceres' TerminationTypeToString, plus CANCELLED.
    using solver::Termination;
    const std::pair<Termination, const char*> expected[] = {
        {Termination::Convergence, "CONVERGENCE"}, {Termination::NoConvergence, "NO_CONVERGENCE"},
        {Termination::Failure, "FAILURE"},         {Termination::UserSuccess, "USER_SUCCESS"},
        {Termination::UserFailure, "USER_FAILURE"}, {Termination::Cancelled, "CANCELLED"}};
    for (const auto& [termination, name] : expected)
        QCOMPARE(std::string(solver::terminationName(termination)), std::string(name));
}

QTEST_GUILESS_MAIN(TestIdentification)
#include "tst_identification.moc"
