// storage::StagedFiles, the all-or-nothing save of several files (the wizard's Save page): a
// failed stage or commit leaves nothing -- no temporary, no new file, no folder it made -- and
// the previous versions of replaced files come back on a rollback.

#include "storage/AtomicFile.h"
#include "tests/SmallDisk.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

using namespace Qt::Literals::StringLiterals;

namespace {

QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("<missing>");
}

void write(const QString& path, const QByteArray& bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

QStringList entries(const QString& dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
}

/// The usual save: `replaced` exists (holding "before") and is staged as "after", then `made`,
/// a file that does not exist yet, is staged as "made".
void stageReplacedAndMade(hc::storage::StagedFiles& files, const QString& replaced, const QString& made)
{
    write(replaced, "before");
    QVERIFY(files.stage(replaced, "after").has_value());
    QVERIFY(files.stage(made, "made").has_value());
}

} // namespace

class TestStagedFiles final : public QObject {
    Q_OBJECT
private slots:
    void commitPutsEveryFileInPlaceAndMakesTheFolders()
    {
        QTemporaryDir dir;
        const QString a = dir.filePath(u"new/deeper/a.json"_s), b = dir.filePath(u"b.pdf"_s);
        {
            hc::storage::StagedFiles files;
            stageReplacedAndMade(files, b, a);
            // Staged: nothing visible has changed yet.
            QCOMPARE(contents(b), QByteArray("before"));
            QVERIFY(!QFile::exists(a));
            QVERIFY(files.commit().has_value());
            QCOMPARE(contents(a), QByteArray("made"));
            QCOMPARE(contents(b), QByteArray("after"));
            files.finish();
        }
        QCOMPARE(contents(a), QByteArray("made"));
        // No temporary or previous version is left behind.
        QCOMPARE(entries(dir.path()), (QStringList{u"b.pdf"_s, u"new"_s}));
        QCOMPARE(entries(dir.filePath(u"new/deeper"_s)), QStringList{u"a.json"_s});
        QVERIFY(QFileInfo(a).permissions() & QFileDevice::ReadOther);
    }

    void aReplacedFileKeepsItsPermissions()
    {
        // A file staged over an existing one keeps that file's permissions (a 0600 log is not
        // widened to 0644), by stage() and by a staged stream; a new file gets rw-r--r--.
        QTemporaryDir dir;
        const QString privateFile = dir.filePath(u"private.csv"_s), streamed = dir.filePath(u"streamed.csv"_s);
        const QString made = dir.filePath(u"made.csv"_s);
        const auto owner = QFileDevice::ReadOwner | QFileDevice::WriteOwner;
        for (const QString& path : {privateFile, streamed}) {
            write(path, "before");
            QVERIFY(QFile::setPermissions(path, owner));
        }
        hc::storage::StagedFiles files;
        QVERIFY(files.stage(privateFile, "after").has_value());
        QVERIFY(files.stage(made, "made").has_value());
        hc::storage::AtomicStreamWriter stream(streamed);
        QVERIFY(stream.openForStaging().has_value());
        QVERIFY(stream.write("after").has_value());
        QVERIFY(stream.stageInto(files).has_value());
        QVERIFY(files.commit().has_value());
        files.finish();
        const auto mask = QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadGroup | QFileDevice::WriteGroup
                          | QFileDevice::ReadOther | QFileDevice::WriteOther;
        QCOMPARE(contents(privateFile), QByteArray("after"));
        QCOMPARE(contents(streamed), QByteArray("after"));
        QCOMPARE(QFileInfo(privateFile).permissions() & mask, owner);
        QCOMPARE(QFileInfo(streamed).permissions() & mask, owner);
        QCOMPARE(QFileInfo(made).permissions() & mask, owner | QFileDevice::ReadGroup | QFileDevice::ReadOther);
    }

    void notCommittedLeavesNothing()
    {
        QTemporaryDir dir;
        {
            hc::storage::StagedFiles files;
            stageReplacedAndMade(files, dir.filePath(u"kept.txt"_s), dir.filePath(u"made/two/levels/x.json"_s));
        } // destroyed without commit: the save did not happen
        QCOMPARE(entries(dir.path()), QStringList{u"kept.txt"_s});
        QCOMPARE(contents(dir.filePath(u"kept.txt"_s)), QByteArray("before"));
    }

    void rollbackRestoresThePreviousFiles()
    {
        QTemporaryDir dir;
        const QString old = dir.filePath(u"old.json"_s), fresh = dir.filePath(u"folder/fresh.pdf"_s);
        hc::storage::StagedFiles files;
        stageReplacedAndMade(files, old, fresh);
        QVERIFY(files.commit().has_value());
        QCOMPARE(contents(old), QByteArray("after"));
        // The database write that goes with them failed: back to how it was.
        files.rollback();
        QCOMPARE(contents(old), QByteArray("before"));
        QVERIFY(!QFile::exists(fresh));
        QCOMPARE(entries(dir.path()), QStringList{u"old.json"_s});
    }

    void aFailingCommitUndoesTheFilesPlacedBeforeIt()
    {
        QTemporaryDir dir;
        const QString first = dir.filePath(u"first.json"_s), second = dir.filePath(u"second.pdf"_s);
        hc::storage::StagedFiles files;
        stageReplacedAndMade(files, first, second);
        // Between staging and commit the second target became a folder: its rename fails.
        QVERIFY(QDir().mkpath(second + u"/inside"_s));
        const auto committed = files.commit();
        QVERIFY(!committed.has_value());
        QVERIFY2(committed.error().toString().contains(u"nothing was saved"_s), qPrintable(committed.error().toString()));
        QCOMPARE(contents(first), QByteArray("before"));
        QVERIFY(QFileInfo(second).isDir());
        QCOMPARE(entries(dir.path()), (QStringList{u"first.json"_s, u"second.pdf"_s}));
    }

    void aStageThatFailsLeavesNothing_data()
    {
        QTest::addColumn<bool>("fullDisk");
        QTest::newRow("read-only folder") << false;
        QTest::newRow("full disk") << true;
    }

    void aStageThatFailsLeavesNothing()
    {
        QFETCH(bool, fullDisk);
        QTemporaryDir dir;
        const QString mountPoint = dir.filePath(u"disk"_s);
        QVERIFY(QDir().mkpath(mountPoint));
        hc::test::SmallDisk disk(mountPoint, 64);
        if (!disk.mounted())
            QSKIP(qPrintable(disk.whyNot()));
        if (fullDisk)
            QVERIFY(disk.fill(u"filler"_s));
        else
            QVERIFY(disk.makeReadOnly());
        const QStringList before = entries(mountPoint);
        {
            hc::storage::StagedFiles files;
            QVERIFY(files.stage(dir.filePath(u"made/deeper/a.json"_s), QByteArray(1000, 'a')).has_value());
            const auto staged = files.stage(mountPoint + u"/report.pdf"_s, QByteArray(200000, 'p'));
            QVERIFY(!staged.has_value());
            QVERIFY2(staged.error().toString().contains(u"report.pdf"_s), qPrintable(staged.error().toString()));
            QCOMPARE(entries(mountPoint), before); // no temporary on the full or read-only disk
        } // the caller gives up: the file staged first goes too, with the folder made for it
        QVERIFY(!QFileInfo::exists(dir.filePath(u"made"_s)));
        QCOMPARE(entries(mountPoint), before);
    }
};

QTEST_GUILESS_MAIN(TestStagedFiles)
#include "tst_stagedfiles.moc"
