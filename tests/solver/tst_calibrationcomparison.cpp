// Comparing two calibrations by what they predict (issue 12): two calibrations of one truth with
// different noise agree within their combined uncertainty, two different truths do not, and the
// rigid alignment is checked against an independent closed form (Horn's unit quaternion).

#include "solver/CalibrationComparison.h"
#include "model/Units.h" // after a header with standard includes: Qt 6.4's moc cannot parse <numbers> first
#include "solver/Identification.h"
#include "solver/Planning.h"
#include "solver/Prototype.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <Eigen/Geometry>

#include <QTest>

#include <random>

using namespace hc;

namespace {

struct Calibrated {
    solver::ComparedCalibration input;
    solver::CalibrationSummary summary;
};

/// Simulate a session of `truth` with noise seed `seed` on the paper plan and calibrate it.
Calibrated calibrated(const model::ErrorParameters& truth, std::uint64_t seed, const Eigen::Vector3d& centre = {0, 0, 1500})
{
    const model::MachineGeometry g;
    solver::PlanOptions plan;
    plan.centre = centre;
    const auto poses = solver::planMeasurements(g, plan);
    if (!poses)
        qFatal("plan: %s", poses.error().message.c_str());
    solver::SimulationOptions sim;
    sim.seed = seed;
    const auto session = solver::simulateSession(model::Machine{g, truth}, centre, poses->poses, sim);
    if (!session)
        qFatal("simulate: %s", session.error().message.c_str());
    Calibrated c;
    c.summary = solver::calibrate(g, *session);
    c.input.estimate = c.summary.estimate;
    c.input.session = *session;
    return c;
}

/// Horn (1987): the rotation of the least-squares rigid alignment is the unit quaternion of the
/// largest eigenvalue of the symmetric 4 × 4 matrix built from the cross-covariance.
Eigen::Matrix3d hornRotation(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& onto)
{
    Eigen::Vector3d pc = Eigen::Vector3d::Zero(), qc = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < from.size(); ++i) {
        pc += from[i];
        qc += onto[i];
    }
    pc /= static_cast<double>(from.size());
    qc /= static_cast<double>(from.size());
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < from.size(); ++i)
        S += (from[i] - pc) * (onto[i] - qc).transpose();
    const double xx = S(0, 0), xy = S(0, 1), xz = S(0, 2), yx = S(1, 0), yy = S(1, 1), yz = S(1, 2), zx = S(2, 0), zy = S(2, 1),
                 zz = S(2, 2);
    Eigen::Matrix4d N;
    N << xx + yy + zz, yz - zy, zx - xz, xy - yx, //
        yz - zy, xx - yy - zz, xy + yx, zx + xz,  //
        zx - xz, xy + yx, -xx + yy - zz, yz + zy, //
        xy - yx, zx + xz, yz + zy, -xx - yy + zz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(N);
    const Eigen::Vector4d v = eigen.eigenvectors().col(3);
    return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized().toRotationMatrix();
}

} // namespace

class TestCalibrationComparison final : public QObject {
    Q_OBJECT
private slots:
    void alignmentRecoversARigidMotion();
    void alignmentAgreesWithHorn();
    void gridIsReachable();
    void covarianceAgreesWithTheIdentification();
    void sameTruthAgreesWithinUncertainty();
    void differentTruthsDisagree();
    void calibrationAgainstItselfIsZero();
    void refusesBadOptions();
};

void TestCalibrationComparison::alignmentRecoversARigidMotion()
{
    // A set-up moved rigidly: the same points rotated by 40″ about a skew axis and shifted.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-200, 200);
    std::vector<Eigen::Vector3d> a, b;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(40 * model::kRadPerArcsec, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(0.012, -0.030, 0.004); // mm
    for (int i = 0; i < 60; ++i) {
        a.emplace_back(u(rng), u(rng), 1550 + u(rng));
        b.push_back(R * a.back() + t);
    }
    const solver::RigidAlignment fit = solver::alignRigidly(b, a); // b onto a: the inverse motion
    QVERIFY((fit.R - R.transpose()).norm() < 1e-12);
    QVERIFY((fit.t + R.transpose() * t).norm() < 1e-9);
    QVERIFY(fit.rmsError < 1e-9);
}

void TestCalibrationComparison::alignmentAgreesWithHorn()
{
    // Points that are not a rigid copy (a residual remains): Kabsch's SVD and Horn's quaternion,
    // two independent closed forms of the same optimum, give the same rotation.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Eigen::Vector3d> a, b;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, -1, 0.4).normalized()).toRotationMatrix();
    for (int i = 0; i < 40; ++i) {
        a.emplace_back(100 * u(rng), 100 * u(rng), 100 * u(rng));
        b.push_back(R * a.back() + Eigen::Vector3d(5, -2, 1) + 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
    }
    const solver::RigidAlignment fit = solver::alignRigidly(b, a);
    const Eigen::Matrix3d horn = hornRotation(b, a);
    QVERIFY2((fit.R - horn).norm() < 1e-10, qPrintable(QString::number((fit.R - horn).norm())));
    QVERIFY(std::abs(fit.R.determinant() - 1) < 1e-12);
    QVERIFY(fit.rmsError > 0.1); // the noise stays
    // No other rotation does better: a small turn away from the optimum raises the residual.
    double square = 0;
    const Eigen::Matrix3d turned = Eigen::AngleAxisd(1e-3, Eigen::Vector3d::UnitZ()).toRotationMatrix() * fit.R;
    Eigen::Vector3d pc = Eigen::Vector3d::Zero(), qc = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < a.size(); ++i) {
        pc += b[i] / static_cast<double>(a.size());
        qc += a[i] / static_cast<double>(a.size());
    }
    for (std::size_t i = 0; i < a.size(); ++i)
        square += (turned * (b[i] - pc) + qc - a[i]).squaredNorm();
    QVERIFY(std::sqrt(square / static_cast<double>(a.size())) > fit.rmsError);
}

void TestCalibrationComparison::gridIsReachable()
{
    const model::MachineGeometry g;
    const auto poses = solver::workspacePoses(g, {});
    QVERIFY2(poses.size() > 100, qPrintable(QString::number(poses.size())));
    const model::Machine nominal{g, {}};
    for (const auto& r : poses)
        QVERIFY(model::checkLimits(g, r, model::actuatorReadings(nominal, r)).empty());
}

void TestCalibrationComparison::covarianceAgreesWithTheIdentification()
{
    // The recomputed covariance's diagonal against the identification's own 1σ of stage 1.
    const auto c = calibrated(solver::paperErrors(7), 21);
    QVERIFY2(c.summary.ok(), c.summary.message.c_str());
    const auto cov = solver::linearisedCovariance({}, c.input.estimate, c.input.session);
    QVERIFY(cov);
    QCOMPARE(cov->stage1Rank, c.summary.stage1.rank);
    QCOMPARE(cov->stage2Rank, c.summary.stage2.rank);
    QVERIFY(std::abs(cov->sigmaHat1Um - c.summary.stage1.sigmaHat) < 0.02 * c.summary.stage1.sigmaHat);
    for (int i = 0; i < model::kStage1Count; ++i) {
        const double mine = std::sqrt(cov->covariance(i, i));
        const double theirs = c.summary.sigma.at(i);
        QVERIFY2(std::abs(mine - theirs) <= 0.05 * theirs + 1e-6,
                 qPrintable(QStringLiteral("parameter %1: %2 vs %3").arg(i).arg(mine).arg(theirs)));
    }
}

void TestCalibrationComparison::sameTruthAgreesWithinUncertainty()
{
    // Six pairs of sessions of one machine, each with its own noise: at 99 % confidence a pair
    // may exceed the bound by chance once in a hundred; more than one of six would mean the
    // propagated uncertainty is too small (at half the true σ nearly every pair exceeds).
    const auto truth = solver::paperErrors(7);
    int exceeding = 0;
    double largestRatio = 0;
    for (std::uint64_t seed = 21; seed < 33; seed += 2) {
        const auto a = calibrated(truth, seed), b = calibrated(truth, seed + 1);
        QVERIFY(a.summary.ok() && b.summary.ok());
        QVERIFY(a.input.estimate != b.input.estimate);
        const auto r = solver::compareCalibrations({}, a.input, b.input);
        QVERIFY2(r, r ? "" : r.error().message.c_str());
        QVERIFY(r->poses.size() > 100);
        for (const auto* group : {&r->actuators, &r->tip})
            for (const solver::ComparedQuantity& q : *group) {
                QVERIFY(q.maxUm > 0); // noise does move the predictions
                QVERIFY(q.maxSigmaUm > 0);
                QCOMPARE(q.exceeds, q.maxRatio > r->bound);
                largestRatio = std::max(largestRatio, q.maxRatio);
            }
        // The simultaneous bound of a few hundred correlated points: above a single point's 2.58 (99 %).
        QVERIFY2(r->bound > 2.58 && r->bound < 6, qPrintable(QString::number(r->bound)));
        exceeding += r->exceeds ? 1 : 0;
    }
    qInfo("%d of 6 pairs exceed; largest |B - A| / sigma %.2f", exceeding, largestRatio);
    QVERIFY(exceeding <= 1);
}

void TestCalibrationComparison::differentTruthsDisagree()
{
    // A second machine: the first one with a 30 µm longer leg 1 and 15″ more tilt of axis 2.
    const auto truth = solver::paperErrors(7);
    auto other = truth;
    other.legs[model::legOffsetIndex(0)] += 30;
    other.serial[model::U2X] += 15;
    const auto a = calibrated(truth, 21), b = calibrated(other, 22);
    QVERIFY(a.summary.ok() && b.summary.ok());
    const auto r = solver::compareCalibrations({}, a.input, b.input);
    QVERIFY(r);
    QVERIFY(r->exceeds);
    QVERIFY(r->actuators[0].exceeds);
    QVERIFY(r->actuators[0].maxUm > 10);
    bool tipExceeds = false;
    for (const auto& q : r->tip)
        tipExceeds = tipExceeds || q.exceeds;
    QVERIFY(tipExceeds);
}

void TestCalibrationComparison::calibrationAgainstItselfIsZero()
{
    const auto a = calibrated(solver::paperErrors(7), 21);
    const auto r = solver::compareCalibrations({}, a.input, a.input);
    QVERIFY(r);
    for (const auto* group : {&r->actuators, &r->tip})
        for (const solver::ComparedQuantity& q : *group) {
            QVERIFY(q.maxUm < 1e-6);
            QVERIFY(!q.exceeds);
        }
    QVERIFY(r->rotationArcsec < 1e-6);
}

void TestCalibrationComparison::refusesBadOptions()
{
    const auto a = calibrated(solver::paperErrors(7), 21);
    solver::ComparisonOptions o;
    o.confidence = 1.5;
    QVERIFY(!solver::compareCalibrations({}, a.input, a.input, o));
    o = {};
    o.grid.centre = {0, 0, 5000}; // nothing reachable
    const auto r = solver::compareCalibrations({}, a.input, a.input, o);
    QVERIFY(!r);
    QVERIFY(r.error().message.find("reachable") != std::string::npos);
    auto few = a.input;
    few.session.measurements.resize(10);
    QVERIFY(!solver::compareCalibrations({}, few, a.input));
}

QTEST_APPLESS_MAIN(TestCalibrationComparison)
#include "tst_calibrationcomparison.moc"
