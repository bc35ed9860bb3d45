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
    p.input = test::writeToolPathCsv(m_dir.filePath(QStringLiteral("long.csv")), test::denseHelixPath(20000));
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
    p.input = test::writeToolPathCsv(m_dir.filePath(QStringLiteral("longer.csv")), test::denseHelixPath(400000));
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
    p.input = test::writeToolPathCsv(m_dir.filePath(QStringLiteral("stroke.csv")), test::strokeLeavingPath());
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
