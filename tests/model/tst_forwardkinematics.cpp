#include "model/Kinematics.h"
#include "storage/CsvReader.h"
#include "tests/TestData.h"

#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

class TestForwardKinematics final : public QObject {
    Q_OBJECT
private slots:
    void nominalMatchesEquations12_data();
    void nominalMatchesEquations12();
    void referenceCases_data();
    void referenceCases();
    void referencePosition();
};

namespace {

Eigen::Matrix4d homogeneous(const Eigen::Matrix3d& R, const Eigen::Vector3d& p)
{
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = p;
    return T;
}

/// The paper's matrices of Eq. 1, written out literally.
Eigen::Matrix4d paperToolPose(const model::MachineGeometry& g, const model::JointReadings& j)
{
    const double c1 = std::cos(j[0]), s1 = std::sin(j[0]), c2 = std::cos(j[1]), s2 = std::sin(j[1]);
    const double c4 = std::cos(j[3]), s4 = std::sin(j[3]), c5 = std::cos(j[4]), s5 = std::sin(j[4]);
    const double L = g.L0 + g.L1;
    Eigen::Matrix4d A1, A2, A3, A4, A5, Q;
    A1 << 1, 0, 0, 0, 0, c1, -s1, 0, 0, s1, c1, 0, 0, 0, 0, 1;
    A2 << c2, 0, s2, 0, 0, 1, 0, 0, -s2, 0, c2, 0, 0, 0, 0, 1;
    A3 << 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, j[2], 0, 0, 0, 1;
    A4 << c4, -s4, 0, 0, s4, c4, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
    A5 << c5, 0, s5, -L * s5, 0, 1, 0, 0, -s5, 0, c5, L * (1 - c5), 0, 0, 0, 1;
    Q = homogeneous(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, g.L0 + g.L1 + g.L2));
    return A1 * A2 * A3 * A4 * A5 * Q;
}

} // namespace

void TestForwardKinematics::nominalMatchesEquations12_data()
{
    QTest::addColumn<double>("t1");
    QTest::addColumn<double>("t2");
    QTest::addColumn<double>("t3");
    QTest::addColumn<double>("t4");
    QTest::addColumn<double>("t5");
    QTest::newRow("reference") << 0.0 << 0.0 << 0.0 << 0.0 << 0.0;
    QTest::newRow("tilted") << 0.2 << -0.15 << 120.0 << 1.3 << 0.6;
    QTest::newRow("negative wrist") << -0.1 << 0.3 << 250.0 << -2.9 << -1.2;
    QTest::newRow("theta4 only") << 0.0 << 0.0 << 10.0 << 3.0 << 0.0;
}

void TestForwardKinematics::nominalMatchesEquations12()
{
    QFETCH(double, t1);
    QFETCH(double, t2);
    QFETCH(double, t3);
    QFETCH(double, t4);
    QFETCH(double, t5);
    const model::Machine nominal;
    model::JointReadings j;
    j << t1, t2, t3, t4, t5;
    const model::ToolPose pose = model::forwardKinematics(nominal, j);
    const Eigen::Matrix4d expected = paperToolPose(nominal.geometry, j);
    QVERIFY((homogeneous(pose.R, pose.q) - expected).cwiseAbs().maxCoeff() < 1e-10);
}

void TestForwardKinematics::referenceCases_data()
{
    QTest::addColumn<QList<double>>("row");
    const std::vector<std::string_view> columns{"theta1_deg", "theta2_deg", "t3_mm", "theta4_deg", "theta5_deg", "qx_mm", "qy_mm",
                                                "qz_mm", "wx", "wy", "wz", "d1_mm", "d2_mm", "d3_mm"};
    const auto csv = storage::readCsvFile(referencePath("fk-cases.csv"), columns);
    QVERIFY2(csv.has_value(), csv ? "" : qPrintable(csv.error().toString()));
    QCOMPARE(csv->rows.size(), 40u);
    for (const auto& row : csv->rows) {
        QList<double> values;
        for (std::size_t k = 0; k < columns.size(); ++k)
            values << *csv->number(row, k, columns[k]);
        QTest::newRow(qPrintable(u"line %1"_s.arg(row.line))) << values;
    }
}

void TestForwardKinematics::referenceCases()
{
    QFETCH(QList<double>, row);
    static const model::Machine truth = paperTruth();
    Eigen::Matrix<double, 5, 1> deg;
    deg << row[0], row[1], row[2], row[3], row[4];
    const model::JointReadings j = model::readingsFromDegrees(deg);
    const model::ToolPose pose = model::forwardKinematics(truth, j);
    const Eigen::Vector3d d = model::actuatorReadings(truth, j);
    for (int k = 0; k < 3; ++k) {
        QVERIFY2(std::abs(pose.q[k] - row[5 + k]) < 1e-9, qPrintable(u"q[%1] %2 vs %3"_s.arg(k).arg(pose.q[k], 0, 'g', 17).arg(row[5 + k], 0, 'g', 17)));
        QVERIFY2(std::abs(pose.w[k] - row[8 + k]) < 1e-12, qPrintable(u"w[%1] %2 vs %3"_s.arg(k).arg(pose.w[k], 0, 'g', 17).arg(row[8 + k], 0, 'g', 17)));
        QVERIFY2(std::abs(d[k] - row[11 + k]) < 1e-9, qPrintable(u"d[%1] %2 vs %3"_s.arg(k).arg(d[k], 0, 'g', 17).arg(row[11 + k], 0, 'g', 17)));
    }
}

void TestForwardKinematics::referencePosition()
{
    const model::Machine nominal;
    const model::ToolPose pose = model::forwardKinematics(nominal, model::JointReadings::Zero());
    QVERIFY((pose.q - Eigen::Vector3d(0, 0, 1471)).norm() < 1e-12);
    QVERIFY((pose.w - Eigen::Vector3d(0, 0, 1)).norm() < 1e-15);
    const Eigen::Vector3d d = model::actuatorReadings(nominal, model::JointReadings::Zero());
    QVERIFY((d - Eigen::Vector3d::Constant(910.0)).norm() < 1e-12);
}

QTEST_GUILESS_MAIN(TestForwardKinematics)
#include "tst_forwardkinematics.moc"
