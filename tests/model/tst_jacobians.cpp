#include "model/Kinematics.h"
#include "model/Units.h"
#include "solver/Prototype.h"

#include <QTest>

#include <random>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

/// Every analytic or automatic derivative against central finite differences.
class TestJacobians final : public QObject {
    Q_OBJECT
private slots:
    void jointJacobian_data();
    void jointJacobian();
    void serialParameterJacobian_data() { jointJacobian_data(); }
    void serialParameterJacobian();
    void legParameterJacobian_data() { jointJacobian_data(); }
    void legParameterJacobian();
};

namespace {

Eigen::Matrix<double, 6, 1> poseVector(const model::Machine& m, const model::JointReadings& r)
{
    const model::ToolPose p = model::forwardKinematics(m, r);
    Eigen::Matrix<double, 6, 1> v;
    v << p.q, p.w;
    return v;
}

struct Case {
    model::Machine machine;
    model::JointReadings readings;
};

Case makeCase(int seed)
{
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Case c{{model::MachineGeometry{}, solver::randomErrors(rng, {100, 100})}, {}};
    c.readings << 0.3 * u(rng), 0.3 * u(rng), 200 + 150 * u(rng), 3 * u(rng), 1.2 * u(rng);
    return c;
}

} // namespace

void TestJacobians::jointJacobian_data()
{
    QTest::addColumn<int>("seed");
    for (int s = 1; s <= 8; ++s)
        QTest::newRow(qPrintable(u"seed %1"_s.arg(s))) << s;
}

void TestJacobians::jointJacobian()
{
    QFETCH(int, seed);
    const Case c = makeCase(seed);
    const Eigen::Matrix<double, 6, 5> J = model::jointJacobian(c.machine, c.readings);
    for (int k = 0; k < 5; ++k) {
        const double h = k == model::T3 ? 1e-4 : 1e-7;
        model::JointReadings a = c.readings, b = c.readings;
        a[k] += h;
        b[k] -= h;
        const Eigen::Matrix<double, 6, 1> fd = (poseVector(c.machine, a) - poseVector(c.machine, b)) / (2 * h);
        QVERIFY2((J.col(k) - fd).norm() <= 1e-6 * (1 + fd.norm()),
                 qPrintable(u"joint %1: |J − FD| = %2"_s.arg(k + 1).arg((J.col(k) - fd).norm())));
    }
}

void TestJacobians::serialParameterJacobian()
{
    QFETCH(int, seed);
    const Case c = makeCase(seed);
    const auto J = model::serialParameterJacobian(c.machine, c.readings);
    for (int k = 0; k < model::kSerialCount; ++k) {
        const double h = 1e-2; // arcsec or µm
        model::Machine a = c.machine, b = c.machine;
        a.errors.serial[static_cast<std::size_t>(k)] += h;
        b.errors.serial[static_cast<std::size_t>(k)] -= h;
        const Eigen::Matrix<double, 6, 1> fd = (poseVector(a, c.readings) - poseVector(b, c.readings)) / (2 * h);
        QVERIFY2((J.col(k) - fd).norm() <= 1e-7 * (1 + fd.norm()),
                 qPrintable(u"%1: |J − FD| = %2"_s.arg(QLatin1StringView(model::serialParameters()[static_cast<std::size_t>(k)].name.data()))
                                .arg((J.col(k) - fd).norm())));
    }
    // Derivatives of lengths really are in mm per arcsec: a 1 arcsec offset on θ1 moves the tip
    // by about its distance from the θ1 axis × 4.85e-6.
    QVERIFY(J.col(model::DTH1).head<3>().norm() > 1e-3);
}

void TestJacobians::legParameterJacobian()
{
    QFETCH(int, seed);
    const Case c = makeCase(seed);
    const auto J = model::legParameterJacobian(c.machine, c.readings);
    for (int k = 0; k < model::kLegCount; ++k) {
        const double h = 1e-2;
        model::Machine a = c.machine, b = c.machine;
        a.errors.legs[static_cast<std::size_t>(k)] += h;
        b.errors.legs[static_cast<std::size_t>(k)] -= h;
        const Eigen::Vector3d fd = (model::actuatorReadings(a, c.readings) - model::actuatorReadings(b, c.readings)) / (2 * h);
        QVERIFY((J.col(k) - fd).norm() <= 1e-9);
    }
    // dd_i enters the reading of leg i only, with slope −1 µm per µm.
    QVERIFY(std::abs(J(0, model::legOffsetIndex(0)) + 1e-3) < 1e-15);
    QVERIFY(std::abs(J(1, model::legOffsetIndex(0))) < 1e-15);
}

QTEST_GUILESS_MAIN(TestJacobians)
#include "tst_jacobians.moc"
