#include "model/Kinematics.h"
#include "model/Units.h"
#include "solver/Prototype.h"

#include <QTest>

#include <numbers>
#include <random>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

class TestInverseKinematics final : public QObject {
    Q_OBJECT
private slots:
    void roundTripRandomPoses_data();
    void roundTripRandomPoses();
    void referencePosition();
    void singularWristKeepsPreferredTheta4();
    void badInput_data();
    void badInput();
    void compensatedConverges_data();
    void compensatedConverges();
    void compensatedKeepsTheBranch();
    void compensatedFailsInsteadOfLying();
    void limitsReportWhatAndHowMuch();
};

namespace {

/// Random readings spread over the working range, wrist away from the singularity.
model::JointReadings randomReadings(std::mt19937_64& rng, bool negativeWrist)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    model::JointReadings r;
    r << 0.35 * u(rng), 0.35 * u(rng), 200 + 200 * u(rng), std::numbers::pi * u(rng), (0.05 + 1.45 * (0.5 + 0.5 * u(rng)));
    if (negativeWrist)
        r[model::Theta5] = -r[model::Theta5];
    return r;
}

} // namespace

void TestInverseKinematics::roundTripRandomPoses_data()
{
    QTest::addColumn<bool>("negative");
    QTest::newRow("positive branch") << false;
    QTest::newRow("negative branch") << true;
}

void TestInverseKinematics::roundTripRandomPoses()
{
    QFETCH(bool, negative);
    const model::Machine nominal;
    std::mt19937_64 rng(negative ? 11 : 7);
    model::IkOptions options;
    options.branch = negative ? model::Branch::Negative : model::Branch::Positive;
    int reachable = 0;
    for (int i = 0; i < 10000; ++i) {
        const model::JointReadings r = randomReadings(rng, negative);
        const model::ToolPose pose = model::forwardKinematics(nominal, r);
        const auto ik = model::nominalInverseKinematics(nominal.geometry, pose.q, pose.w, options);
        QVERIFY2(ik.has_value(), ik ? "" : ik.error().message.c_str());
        QVERIFY2(std::abs((*ik)[0] - r[0]) < 1e-9 && std::abs((*ik)[1] - r[1]) < 1e-9 && std::abs((*ik)[2] - r[2]) < 1e-9,
                 qPrintable(u"pose %1: central leg differs"_s.arg(i)));
        QVERIFY(std::abs(model::wrapAngle((*ik)[3] - r[3])) < 1e-9);
        QVERIFY(std::abs((*ik)[4] - r[4]) < 1e-9);
        // The other branch reaches the same pose with θ5 mirrored and θ4 turned by 180°.
        model::IkOptions other = options;
        other.branch = negative ? model::Branch::Positive : model::Branch::Negative;
        const auto mirrored = model::nominalInverseKinematics(nominal.geometry, pose.q, pose.w, other);
        QVERIFY(mirrored.has_value());
        QVERIFY(std::abs((*mirrored)[4] + r[4]) < 1e-9);
        const model::ToolPose back = model::forwardKinematics(nominal, *mirrored);
        QVERIFY((back.q - pose.q).norm() < 1e-9);
        QVERIFY((back.w - pose.w).norm() < 1e-12);
        if (model::checkLimits(nominal.geometry, *ik, model::actuatorReadings(nominal, *ik)).empty())
            ++reachable;
    }
    QVERIFY(reachable > 1000); // the sample really covers the workspace, not only its outside
}

void TestInverseKinematics::referencePosition()
{
    const model::Machine nominal;
    const auto ik = model::nominalInverseKinematics(nominal.geometry, {0, 0, 1471}, {0, 0, 1});
    QVERIFY(ik.has_value());
    QVERIFY(ik->norm() < 1e-12);
    const Eigen::Vector3d d = model::actuatorReadings(nominal, *ik);
    QVERIFY((d - Eigen::Vector3d::Constant(910)).norm() < 1e-12);
    QVERIFY(model::checkLimits(nominal.geometry, *ik, d).empty());
}

void TestInverseKinematics::singularWristKeepsPreferredTheta4()
{
    const model::Machine nominal;
    model::JointReadings r;
    r << 0.1, -0.05, 150, 0.0, 0.0; // tool along the central leg: θ4 is free
    const model::ToolPose pose = model::forwardKinematics(nominal, r);
    for (const double preferred : {0.0, 0.7, -2.5}) {
        model::IkOptions o;
        o.preferredTheta4 = preferred;
        for (const auto branch : {model::Branch::Positive, model::Branch::Negative}) {
            o.branch = branch;
            const auto ik = model::nominalInverseKinematics(nominal.geometry, pose.q, pose.w, o);
            QVERIFY(ik.has_value());
            QVERIFY(std::isfinite((*ik)[3]));
            QCOMPARE((*ik)[3], preferred);
            QVERIFY(std::abs((*ik)[4]) < 1e-9);
            QVERIFY((model::forwardKinematics(nominal, *ik).q - pose.q).norm() < 1e-9);
        }
        // The compensated solution on an erroneous model converges there too.
        std::mt19937_64 rng(5);
        const model::Machine erroneous{nominal.geometry, solver::randomErrors(rng)};
        const auto c = model::compensatedInverseKinematics(erroneous, pose.q, pose.w, o);
        QVERIFY2(c.has_value(), c ? "" : c.error().message.c_str());
        QVERIFY(c->positionError <= 1e-9);
        // At the singularity the errors, not the caller, decide θ4 and the sign of θ5; whichever
        // branch is asked for, the answer is a converged solution just off the singularity.
        for (const auto branch : {model::Branch::Positive, model::Branch::Negative}) {
            o.branch = branch;
            const auto b = model::compensatedInverseKinematics(erroneous, pose.q, pose.w, o);
            QVERIFY(b.has_value());
            QVERIFY(std::abs(b->joints[model::Theta5]) < 1e-3);
            QVERIFY((model::forwardKinematics(erroneous, b->joints).q - pose.q).norm() <= 1e-9);
        }
        o.branch = model::Branch::Positive;
    }
}

void TestInverseKinematics::badInput_data()
{
    QTest::addColumn<QList<double>>("pose");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const int invalid = static_cast<int>(model::ModelError::Code::InvalidInput);
    const int unreachable = static_cast<int>(model::ModelError::Code::Unreachable);
    QTest::newRow("NaN position") << QList<double>{nan, 0, 1471, 0, 0, 1} << invalid << u"finite"_s;
    QTest::newRow("infinite approach") << QList<double>{0, 0, 1471, 0, std::numeric_limits<double>::infinity(), 1} << invalid << u"finite"_s;
    QTest::newRow("zero approach") << QList<double>{0, 0, 1471, 0, 0, 0} << invalid << u"zero"_s;
    QTest::newRow("non-unit approach") << QList<double>{0, 0, 1471, 0, 0, 1.01} << invalid << u"unit"_s;
    QTest::newRow("behind the base") << QList<double>{0, 0, -500, 0, 0, 1} << unreachable << u"base"_s;
    QTest::newRow("at the U joint") << QList<double>{0, 0, 340, 0, 0, 1} << unreachable << u"U joint"_s;
}

void TestInverseKinematics::badInput()
{
    QFETCH(QList<double>, pose);
    QFETCH(int, code);
    QFETCH(QString, message);
    const model::Machine nominal;
    const Eigen::Vector3d q(pose[0], pose[1], pose[2]), w(pose[3], pose[4], pose[5]);
    const auto ik = model::nominalInverseKinematics(nominal.geometry, q, w);
    QVERIFY(!ik.has_value());
    QCOMPARE(static_cast<int>(ik.error().code), code);
    QVERIFY2(QString::fromStdString(ik.error().message).contains(message), ik.error().message.c_str());
    const auto c = model::compensatedInverseKinematics(nominal, q, w);
    QVERIFY(!c.has_value());
}

void TestInverseKinematics::compensatedConverges_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<bool>("negative");
    for (int s = 1; s <= 20; ++s)
        QTest::newRow(qPrintable(u"errors seed %1%2"_s.arg(s).arg(s % 2 ? u""_s : u", negative"_s))) << s << (s % 2 == 0);
}

void TestInverseKinematics::compensatedConverges()
{
    QFETCH(int, seed);
    QFETCH(bool, negative);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const model::Machine machine{model::MachineGeometry{}, solver::randomErrors(rng, {100.0, 100.0})};
    model::IkOptions o;
    o.branch = negative ? model::Branch::Negative : model::Branch::Positive;
    for (int i = 0; i < 200; ++i) {
        // A target the erroneous machine can reach: its own forward kinematics.
        const model::JointReadings r = randomReadings(rng, negative);
        const model::ToolPose target = model::forwardKinematics(machine, r);
        const auto c = model::compensatedInverseKinematics(machine, target.q, target.w, o);
        QVERIFY2(c.has_value(), c ? "" : c.error().message.c_str());
        const model::ToolPose reached = model::forwardKinematics(machine, c->joints);
        QVERIFY2((reached.q - target.q).norm() <= 1e-9, qPrintable(u"position error %1 mm"_s.arg((reached.q - target.q).norm())));
        QVERIFY((reached.w - target.w).norm() <= 1e-10);
        QVERIFY(c->iterations <= 10);
        QVERIFY((c->actuators - model::actuatorReadings(machine, c->joints)).norm() < 1e-12);
    }
}

void TestInverseKinematics::compensatedKeepsTheBranch()
{
    std::mt19937_64 rng(17);
    const model::Machine erroneous{model::MachineGeometry{}, solver::randomErrors(rng, {100, 100})};
    for (int i = 0; i < 200; ++i) {
        const model::JointReadings r = randomReadings(rng, i % 2 == 1);
        const model::ToolPose target = model::forwardKinematics(erroneous, r);
        for (const auto branch : {model::Branch::Positive, model::Branch::Negative}) {
            model::IkOptions o;
            o.branch = branch;
            const auto c = model::compensatedInverseKinematics(erroneous, target.q, target.w, o);
            QVERIFY2(c.has_value(), c ? "" : c.error().message.c_str());
            QCOMPARE(c->joints[model::Theta5] >= 0, branch == model::Branch::Positive);
            QVERIFY((model::forwardKinematics(erroneous, c->joints).q - target.q).norm() <= 1e-9);
        }
    }
}

void TestInverseKinematics::compensatedFailsInsteadOfLying()
{
    const model::Machine nominal;
    model::IkOptions o;
    o.maxIterations = 0; // the closed-form seed alone cannot meet 1e-9 mm on an erroneous model
    std::mt19937_64 rng(3);
    const model::Machine erroneous{nominal.geometry, solver::randomErrors(rng)};
    const auto c = model::compensatedInverseKinematics(erroneous, {20, 30, 1500}, {0, 0, 1}, o);
    QVERIFY(!c.has_value());
    QCOMPARE(c.error().code, model::ModelError::Code::NoConvergence);
    QVERIFY(QString::fromStdString(c.error().message).contains(u"did not converge"_s));
}

void TestInverseKinematics::limitsReportWhatAndHowMuch()
{
    const model::MachineGeometry g;
    model::JointReadings r = model::JointReadings::Zero();
    r[model::Theta5] = 95 * model::kRadPerDeg;
    const auto v = model::checkLimits(g, r, {905, 1000, 1720});
    QCOMPARE(v.size(), 3u);
    QCOMPARE(QString::fromStdString(v[0].limit), u"d1"_s);
    QVERIFY(std::abs(v[0].excess - 5) < 1e-12);
    QCOMPARE(QString::fromStdString(v[1].limit), u"d3"_s);
    QVERIFY(std::abs(v[1].excess - 10) < 1e-12);
    QCOMPARE(QString::fromStdString(v[2].limit), u"theta5"_s);
    QVERIFY(std::abs(v[2].excess - 5) < 1e-9);
    QVERIFY(model::checkLimits(g, model::JointReadings::Zero(), {910, 1710, 1300}).empty());
}

QTEST_GUILESS_MAIN(TestInverseKinematics)
#include "tst_inversekinematics.moc"
