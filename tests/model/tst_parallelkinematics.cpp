#include "model/Kinematics.h"
#include "model/Units.h"
#include "solver/Prototype.h"

#include <QTest>

#include <random>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

class TestParallelKinematics final : public QObject {
    Q_OBJECT
private slots:
    void recoversCentralLeg_data();
    void recoversCentralLeg();
    void referencePosition();
    void outsideTheWorkspace_data();
    void outsideTheWorkspace();
};

void TestParallelKinematics::recoversCentralLeg_data()
{
    QTest::addColumn<int>("seed");
    QTest::addColumn<double>("bound");
    for (int s = 1; s <= 10; ++s)
        QTest::newRow(qPrintable(u"seed %1, ±25"_s.arg(s))) << s << 25.0;
    for (int s = 11; s <= 15; ++s)
        QTest::newRow(qPrintable(u"seed %1, ±100"_s.arg(s))) << s << 100.0;
}

void TestParallelKinematics::recoversCentralLeg()
{
    QFETCH(int, seed);
    QFETCH(double, bound);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const model::Machine machine{model::MachineGeometry{}, solver::randomErrors(rng, {bound, bound})};
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int solved = 0;
    for (int i = 0; i < 500; ++i) {
        model::JointReadings r = model::JointReadings::Zero();
        r << 0.3 * u(rng), 0.3 * u(rng), 250 + 250 * u(rng), 0, 0;
        const Eigen::Vector3d d = model::actuatorReadings(machine, r);
        const bool inStroke = (d.array() >= 910).all() && (d.array() <= 1710).all();
        const auto s = model::parallelForwardKinematics(machine, d);
        QCOMPARE(s.has_value(), inStroke);
        if (!s)
            continue;
        ++solved;
        QVERIFY(s->residual <= 1e-9);
        QVERIFY2((s->centralLeg - r.head<3>()).cwiseAbs().maxCoeff() < 1e-9,
                 qPrintable(u"central leg off by %1"_s.arg((s->centralLeg - r.head<3>()).cwiseAbs().maxCoeff())));
        // Platform position agrees to 1e-9 mm.
        model::JointReadings back = r;
        back.head<3>() = s->centralLeg;
        QVERIFY((model::platformPose(machine, back).p - model::platformPose(machine, r).p).norm() < 1e-9);
        QVERIFY(s->iterations < 20);
    }
    QVERIFY(solved > 100);
}

void TestParallelKinematics::referencePosition()
{
    const model::Machine nominal;
    const auto s = model::parallelForwardKinematics(nominal, {910, 910, 910});
    QVERIFY(s.has_value());
    QVERIFY(s->centralLeg.norm() < 1e-9);
}

void TestParallelKinematics::outsideTheWorkspace_data()
{
    QTest::addColumn<QList<double>>("actuators");
    QTest::addColumn<QString>("message");
    QTest::newRow("below stroke") << QList<double>{900, 950, 950} << u"d1"_s;
    QTest::newRow("above stroke") << QList<double>{1000, 1800, 1000} << u"d2"_s;
    QTest::newRow("NaN") << QList<double>{1000, std::numeric_limits<double>::quiet_NaN(), 1000} << u"finite"_s;
}

void TestParallelKinematics::outsideTheWorkspace()
{
    QFETCH(QList<double>, actuators);
    QFETCH(QString, message);
    const model::Machine nominal;
    const auto s = model::parallelForwardKinematics(nominal, {actuators[0], actuators[1], actuators[2]});
    QVERIFY(!s.has_value());
    QVERIFY2(QString::fromStdString(s.error().message).contains(message), s.error().message.c_str());
    // Far outside even when strokes are ignored: no pose has legs this unequal.
    const auto far = model::parallelForwardKinematics(nominal, {910, 1710, 200}, std::nullopt, true);
    QVERIFY(!far.has_value());
}

QTEST_GUILESS_MAIN(TestParallelKinematics)
#include "tst_parallelkinematics.moc"
