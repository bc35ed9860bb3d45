// The compensation as a job (issue 10, the window's "Compensate a program…"): it reports
// progress as it reads, delivers the summary, writes the program; Cancel stops it before the
// program is committed (no file); a refused path fails with its line and writes nothing.

#include "core/CompensateJob.h"
#include "storage/AxisProgramFile.h"
#include "tests/ToolPathSamples.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace hc;

namespace {

QString writeCsv(const QString& path, const std::vector<model::ToolPathItem>& items)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("write");
    f.write("# hybridcal tool path\nx_mm,y_mm,z_mm,i,j,k,feed_mm_per_min\n");
    for (const auto& p : items)
        f.write(QByteArray::number(p.position.x(), 'f', 9) + ',' + QByteArray::number(p.position.y(), 'f', 9) + ','
                + QByteArray::number(p.position.z(), 'f', 9) + ',' + QByteArray::number(p.toolVector.x(), 'f', 12) + ','
                + QByteArray::number(p.toolVector.y(), 'f', 12) + ',' + QByteArray::number(p.toolVector.z(), 'f', 12) + ','
                + QByteArray::number(p.feedMmPerMin) + '\n');
    return path;
}

/// A long path of closely spaced points: a helix, 0.1 mm between points.
std::vector<model::ToolPathItem> longPath(int points) { return test::helixPath(points, 60, points * 0.1 / (2 * test::kPathPi * 60)); }

} // namespace

class TestCompensateJob final : public QObject {
    Q_OBJECT
private slots:
    void runsWithProgress();
    void cancelWritesNothing();
    void refusalNamesTheLine();

private:
    QTemporaryDir m_dir;
};

void TestCompensateJob::runsWithProgress()
{
    core::CompensateParams p;
    p.input = writeCsv(m_dir.filePath(QStringLiteral("long.csv")), longPath(20000));
    p.output = m_dir.filePath(QStringLiteral("long.nc"));
    p.modelLabel = QStringLiteral("calibration 3");
    std::unique_ptr<core::CompensateJob> job(core::makeCompensateJob(p));
    QSignalSpy progress(job.get(), &core::JobBase::progressChanged);
    QSignalSpy succeeded(job.get(), &core::JobBase::succeeded);
    job->start();
    QVERIFY(succeeded.wait(60000));
    QVERIFY(progress.count() >= 1);
    QCOMPARE(job->progress().done, 1000);
    QCOMPARE(job->result()->summary.inputPoints, 20000);
    storage::AxisProgramInfo info;
    qint64 motion = 0;
    const auto read = storage::readAxisProgram(p.output, [&](const model::AxisBlock& b) -> std::expected<void, storage::FileError> {
        motion += b.kind == model::AxisBlock::Kind::Feed || b.kind == model::AxisBlock::Kind::Rapid;
        return {};
    });
    QVERIFY(read);
    QCOMPARE(motion, job->result()->summary.motionBlocks);
    QVERIFY(std::find(read->header.metadata.begin(), read->header.metadata.end(),
                      std::pair<std::string, std::string>{"model", "calibration 3"})
            != read->header.metadata.end());
}

void TestCompensateJob::cancelWritesNothing()
{
    core::CompensateParams p;
    p.input = writeCsv(m_dir.filePath(QStringLiteral("longer.csv")), longPath(400000));
    p.output = m_dir.filePath(QStringLiteral("longer.nc"));
    std::unique_ptr<core::CompensateJob> job(core::makeCompensateJob(p));
    QSignalSpy canceled(job.get(), &core::JobBase::canceled);
    QSignalSpy progress(job.get(), &core::JobBase::progressChanged);
    job->start();
    QVERIFY(progress.wait(30000)); // under way
    job->cancel();
    QVERIFY(canceled.wait(30000));
    QCOMPARE(job->outcome(), core::JobBase::Outcome::Canceled);
    QVERIFY(!QFile::exists(p.output));
}

void TestCompensateJob::refusalNamesTheLine()
{
    core::CompensateParams p;
    p.input = writeCsv(m_dir.filePath(QStringLiteral("stroke.csv")), test::strokeLeavingPath());
    p.output = m_dir.filePath(QStringLiteral("stroke.nc"));
    std::unique_ptr<core::CompensateJob> job(core::makeCompensateJob(p));
    QSignalSpy failed(job.get(), &core::JobBase::failed);
    job->start();
    QVERIFY(failed.wait(30000));
    QVERIFY2(job->errorMessage().startsWith(p.input + QLatin1Char(':')) && job->errorMessage().contains(QStringLiteral("stroke")),
             qPrintable(job->errorMessage()));
    QVERIFY(!QFile::exists(p.output));
}

QTEST_GUILESS_MAIN(TestCompensateJob)
#include "tst_compensatejob.moc"
