// "Compensate a program…" (issue 10, in the window): the dialog runs the compensation as a job
// on a small path offscreen, writes the program, and shows the path and the predicted deviation
// before and after compensation on the virtual prototype (or the model-to-nominal correction);
// Cancel leaves no program; the frame is remembered per profile.

#include "UiTestSupport.h"

#include "model/AxisProgram.h"
#include "solver/Prototype.h"
#include "storage/AxisProgramFile.h"
#include "storage/CalibrationRepository.h"
#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "storage/SessionRepository.h"
#include "tests/ToolPathSamples.h"
#include "ui/RecordBrowser.h"
#include "ui/compensation/CompensateDialog.h"
#include "ui/records/CalibrationsPage.h"

#include <QAction>

#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;
using namespace hc;
using ui::CompensateDialog;

namespace {

/// A model from a simulated session: the prototype's errors, identified to within 10 %.
ui::CompensationSource prototypeSource(const QString& profile)
{
    ui::CompensationSource s;
    s.truth = solver::paperErrors(7);
    s.model.errors = *s.truth;
    for (int i = 0; i < model::kParameterCount; ++i)
        s.model.errors.at(i) *= 0.9;
    s.profileName = profile;
    s.calibrationLabel = u"calibration 5"_s;
    return s;
}

} // namespace

class TestCompensateDialog final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void compensatesAndShowsTheResult();
    void correctionWithoutPrototype();
    void cancelWritesNothing();
    void refusalIsShown();
    void fromAStoredCalibration();

private:
    QTemporaryDir m_dir;
};

void TestCompensateDialog::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QCoreApplication::setOrganizationName(u"HybridCal-tests"_s);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.filePath(u"settings"_s));
    QSettings().clear();
}

void TestCompensateDialog::compensatesAndShowsTheResult()
{
    const auto items = test::helixPath(400);
    const QString input = test::writeToolPathCsv(m_dir.filePath(u"helix.csv"_s), items);
    const QString output = m_dir.filePath(u"helix.nc"_s);
    const ui::CompensationSource source = prototypeSource(u"Prototype A"_s);
    CompensateDialog dialog(source);
    // Nothing remembered yet: the frame is zero.
    for (int i = 0; i < 6; ++i)
        QCOMPARE(dialog.frameBox(i)->value(), 0.0);
    dialog.inputEdit()->setText(input);
    dialog.outputEdit()->setText(output);
    const double frame[6] = {5, -3, 2, 0, 0, 10};
    for (int i = 0; i < 6; ++i)
        dialog.frameBox(i)->setValue(frame[i]);
    dialog.toleranceBox()->setValue(1.0);
    dialog.resize(1024, 700);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QTest::mouseClick(dialog.runButton(), Qt::LeftButton);
    QVERIFY(dialog.isRunning());
    QVERIFY(!dialog.runButton()->isEnabled());
    QVERIFY(dialog.cancelButton()->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 60000);
    QVERIFY2(dialog.preview().has_value(), qPrintable(dialog.statusLabel()->text()));
    QCOMPARE(dialog.progressBar()->value(), 1000);
    QVERIFY(dialog.runButton()->isEnabled());

    // The program on disk: as many motion blocks as the summary says, at least one per point,
    // named after the calibration and the profile, in the frame set.
    const auto& summary = dialog.result()->summary;
    QCOMPARE(summary.inputPoints, 400);
    QVERIFY(summary.maxChordDeviationUm <= 1.0);
    qint64 motion = 0;
    const auto read = storage::readAxisProgram(output, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        motion += b.kind == model::AxisBlock::Kind::Feed || b.kind == model::AxisBlock::Kind::Rapid;
        return {};
    });
    QVERIFY(read);
    QCOMPARE(motion, summary.motionBlocks);
    QVERIFY(motion >= 400);
    const auto& meta = read->header.metadata;
    auto has = [&](const std::string& k, const std::string& v) { return std::find(meta.begin(), meta.end(), std::pair{k, v}) != meta.end(); };
    QVERIFY(has("model", "calibration 5"));
    QVERIFY(has("profile", "Prototype A"));
    QVERIFY(has("frame", "5,-3,2,0,0,10"));

    // The evaluation: every point, on the prototype, the frame applied.
    const auto& p = *dialog.preview();
    QVERIFY(p.onPrototype);
    QCOMPARE(p.pathPoints, 400);
    QCOMPARE(int(p.tips.size()), 400);
    QCOMPARE(p.skipped, 0);
    solver::WorkpieceFrame f;
    f.origin = Eigen::Vector3d(5, -3, 2);
    f.rotationDeg = Eigen::Vector3d(0, 0, 10);
    QVERIFY((p.tips[7] - f.toFrameA(items[7].position)).norm() < 1e-9);
    // Point 7 worked out here: the true machine at the nominal and at the model's axis words.
    const model::Machine truth{source.model.geometry, *source.truth};
    const auto nominal = model::compensatedInverseKinematics(model::Machine{source.model.geometry, {}}, p.tips[7], f.approach(items[7].toolVector));
    const auto calibrated = model::compensatedInverseKinematics(source.model, p.tips[7], f.approach(items[7].toolVector));
    QVERIFY(nominal && calibrated);
    const double before7 = (model::toolPoseAtAxes(truth, model::axisValues(*nominal))->q - p.tips[7]).norm() * 1000;
    const double after7 = (model::toolPoseAtAxes(truth, model::axisValues(*calibrated))->q - p.tips[7]).norm() * 1000;
    QVERIFY(std::abs(p.beforeUm[7] - before7) < 1e-6);
    QVERIFY(std::abs(p.afterUm[7] - after7) < 1e-6);
    // The paper's errors move the tool by far more than the tolerance; a model within 10 % of
    // them removes most of it.
    QVERIFY2(p.maxBeforeUm > 50, qPrintable(QString::number(p.maxBeforeUm)));
    QVERIFY2(p.maxAfterUm < 0.2 * p.maxBeforeUm, qPrintable(QString::number(p.maxAfterUm)));
    QVERIFY(p.alignedAfterUm < p.alignedBeforeUm);
    QVERIFY(p.alignedBeforeUm <= p.maxBeforeUm + 1e-9);
    for (int a = 0; a < 3; ++a) {
        QVERIFY(p.axisMin[std::size_t(a)] >= source.model.geometry.actuatorMin());
        QVERIFY(p.axisMax[std::size_t(a)] <= source.model.geometry.actuatorMax());
    }

    // The figures shown.
    const QString text = dialog.figuresLabel()->text();
    QVERIFY2(text.contains(u"400 points"_s), qPrintable(text));
    QVERIFY(text.contains(u"%1 motion blocks"_s.arg(summary.motionBlocks)));
    QVERIFY(text.contains(u"%1 inserted"_s.arg(summary.insertedBlocks)));
    QVERIFY(text.contains(u"virtual prototype"_s));
    QVERIFY(text.contains(u"wrist limit"_s));
    // The plots: the path drawn in both projections, before (red) and after (blue) along it.
    const QColor path(0x33, 0x33, 0x33), red(0xd6, 0x27, 0x28), blue(0x1f, 0x77, 0xb4);
    QVERIFY(uitest::countColour(dialog.xyPlot()->grab().toImage(), path, 30) > 200);
    QVERIFY(uitest::countColour(dialog.xzPlot()->grab().toImage(), path, 30) > 100);
    const QImage deviation = dialog.deviationPlot()->grab().toImage();
    QVERIFY(uitest::countColour(deviation, red, 30) > 100);
    QVERIFY(uitest::countColour(deviation, blue, 30) > 100);
    if (const QByteArray shot = qgetenv("HYBRIDCAL_SCREENSHOT"); !shot.isEmpty())
        dialog.grab().save(QString::fromLocal8Bit(shot));

    // The frame is remembered for this profile only.
    CompensateDialog again(prototypeSource(u"Prototype A"_s));
    for (int i = 0; i < 6; ++i)
        QCOMPARE(again.frameBox(i)->value(), frame[i]);
    CompensateDialog other(prototypeSource(u"Other"_s));
    QCOMPARE(other.frameBox(0)->value(), 0.0);
    QCOMPARE(other.frameBox(5)->value(), 0.0);
}

void TestCompensateDialog::correctionWithoutPrototype()
{
    const QString input = test::writeToolPathCsv(m_dir.filePath(u"cone.csv"_s), test::coneFrustumPath(300));
    ui::CompensationSource source = prototypeSource(u"Shop machine"_s);
    source.truth.reset();
    CompensateDialog dialog(source);
    dialog.inputEdit()->setText(input);
    // A typed path gets the default program beside it.
    emit dialog.inputEdit()->editingFinished();
    QCOMPARE(dialog.outputEdit()->text(), m_dir.filePath(u"cone-compensated.nc"_s));
    dialog.inputEdit()->setText(m_dir.filePath(u"other.apt"_s));
    emit dialog.inputEdit()->editingFinished();
    QCOMPARE(dialog.outputEdit()->text(), m_dir.filePath(u"other-compensated.nc"_s));
    dialog.inputEdit()->setText(input);
    emit dialog.inputEdit()->editingFinished();
    QCOMPARE(dialog.outputEdit()->text(), m_dir.filePath(u"cone-compensated.nc"_s));
    dialog.start();
    QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 60000);
    QVERIFY2(dialog.preview().has_value(), qPrintable(dialog.statusLabel()->text()));
    const auto& p = *dialog.preview();
    QVERIFY(!p.onPrototype);
    QVERIFY(p.afterUm.empty());
    QCOMPARE(p.beforeUm.size(), p.tips.size());
    // The correction is what the uncompensated program would leave on the calibrated model.
    QVERIFY(p.maxBeforeUm > 50);
    QVERIFY(dialog.figuresLabel()->text().contains(u"Correction"_s));
    QVERIFY(QFile::exists(m_dir.filePath(u"cone-compensated.nc"_s)));
}

void TestCompensateDialog::cancelWritesNothing()
{
    const QString input = test::writeToolPathCsv(m_dir.filePath(u"long.csv"_s), test::denseHelixPath(300000));
    const QString output = m_dir.filePath(u"long.nc"_s);
    CompensateDialog dialog(prototypeSource(u"Prototype A"_s));
    dialog.inputEdit()->setText(input);
    dialog.outputEdit()->setText(output);
    dialog.show();
    dialog.start();
    QVERIFY(dialog.isRunning());
    // The window stays responsive while it runs: events are handled and Cancel can be pressed.
    QTest::qWait(200);
    QVERIFY(dialog.isRunning());
    QTest::mouseClick(dialog.cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 30000);
    QVERIFY(!dialog.result().has_value());
    QVERIFY(!dialog.preview().has_value());
    QVERIFY2(dialog.statusLabel()->text().contains(u"Canceled"_s), qPrintable(dialog.statusLabel()->text()));
    QVERIFY(!QFile::exists(output));
    QVERIFY(dialog.runButton()->isEnabled());
}

void TestCompensateDialog::refusalIsShown()
{
    const QString input = test::writeToolPathCsv(m_dir.filePath(u"stroke.csv"_s), test::strokeLeavingPath());
    const QString output = m_dir.filePath(u"stroke.nc"_s);
    CompensateDialog dialog(prototypeSource(u"Prototype A"_s));
    dialog.inputEdit()->setText(input);
    dialog.outputEdit()->setText(output);
    // A program chosen by the user is not replaced by the suggestion.
    emit dialog.inputEdit()->editingFinished();
    QCOMPARE(dialog.outputEdit()->text(), output);
    dialog.start();
    QTRY_VERIFY_WITH_TIMEOUT(!dialog.isRunning(), 30000);
    const QString status = dialog.statusLabel()->text();
    QVERIFY2(status.startsWith(u"Not compensated: "_s) && status.contains(u"stroke.csv:78:"_s)
                 && status.contains(u"outside the stroke"_s),
             qPrintable(status));
    QVERIFY(!QFile::exists(output));
    QVERIFY(!dialog.preview().has_value());
    // A missing input is refused before anything runs.
    dialog.inputEdit()->setText(m_dir.filePath(u"missing.csv"_s));
    dialog.start();
    QVERIFY(!dialog.isRunning());
    QVERIFY(dialog.statusLabel()->text().contains(u"existing file"_s));
}

void TestCompensateDialog::fromAStoredCalibration()
{
    // The calibrations page's action takes the calibration's estimates, its profile's geometry
    // and, for a simulated session, the prototype's true errors.
    auto db = storage::Database::open(m_dir.filePath(u"records.sqlite"_s));
    QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
    storage::MachineProfile profile;
    profile.name = u"Long legs"_s;
    profile.geometry.stroke = 900;
    const auto profileId = storage::ProfileRepository(*db).add(profile);
    QVERIFY(profileId);
    storage::SessionRecord simulated, imported;
    simulated.profileId = imported.profileId = *profileId;
    simulated.created = imported.created = QDateTime::currentDateTimeUtc();
    simulated.source.kind = storage::SessionSource::Kind::Simulated;
    simulated.source.seed = 7;
    simulated.source.truth = solver::paperErrors(7);
    imported.source.kind = storage::SessionSource::Kind::Imported;
    imported.source.fileName = u"shop.csv"_s;
    storage::MeasurementRow row;
    row.measurement.actuators = Eigen::Vector3d(1200, 1200, 1200);
    row.measurement.length = 150;
    simulated.rows = imported.rows = {row};
    const auto simulatedId = storage::SessionRepository(*db).add(simulated);
    const auto importedId = storage::SessionRepository(*db).add(imported);
    QVERIFY2(simulatedId, qPrintable(simulatedId ? QString() : simulatedId.error().toString()));
    QVERIFY2(importedId, qPrintable(importedId ? QString() : importedId.error().toString()));
    for (const qint64 session : {*simulatedId, *importedId}) {
        storage::CalibrationRecord c;
        c.sessionId = session;
        c.created = QDateTime::currentDateTimeUtc();
        c.softwareVersion = u"test"_s;
        c.estimate.serial[0] = 12.5 + double(session);
        QVERIFY(storage::CalibrationRepository(*db).add(c));
    }
    ui::CalibrationsPage page;
    QVERIFY(!page.compensateAction()->isEnabled());
    page.setDatabase(&*db);
    QVERIFY(page.reload());
    QCOMPARE(page.model()->rowCount(), 2);
    for (int row = 0; row < 2; ++row) {
        page.browser()->selectSourceRow(row);
        QVERIFY(page.compensateAction()->isEnabled());
        const auto& c = page.model()->record(row);
        const auto source = page.compensationSource(row);
        QVERIFY2(source, qPrintable(source ? QString() : source.error()));
        QCOMPARE(source->profileName, u"Long legs"_s);
        QCOMPARE(source->model.geometry.stroke, 900.0);
        QCOMPARE(source->model.errors.serial[0], c.estimate.serial[0]);
        QCOMPARE(source->calibrationLabel, u"calibration %1"_s.arg(c.id));
        QCOMPARE(source->truth.has_value(), c.sessionId == *simulatedId);
        if (source->truth)
            QCOMPARE(source->truth->legs, solver::paperErrors(7).legs);
    }
}

QTEST_MAIN(TestCompensateDialog)
#include "tst_compensatedialog.moc"
