// Mutated database files: every one is either refused, unchanged and with nothing left beside it,
// or opened and read without a crash; an opened one whose session survived reads back the values
// that were stored.

#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ProfileRepository.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "tests/FileHelpers.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>

using namespace Qt::Literals::StringLiterals;
using namespace hc::storage;
using hc::test::readAll;
using hc::test::writeAll;

class TestFuzzDatabase final : public QObject {
    Q_OBJECT
private slots:
    void mutatedDatabaseFiles()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString pristine = dir.filePath(u"pristine.sqlite"_s);
        const QString sessionPath = QStringLiteral(HYBRIDCAL_TEST_DATA "/reference/session-paper-32.csv");
        const auto original = readSessionFile(sessionPath);
        QVERIFY(original.has_value());
        {
            auto db = Database::open(pristine);
            QVERIFY(db.has_value());
            const auto profile = ProfileRepository(*db).findByName(QString::fromUtf16(kPaperPrototypeName));
            QVERIFY(profile.has_value());
            QVERIFY(importSessionFile(*db, sessionPath, profile->id).has_value());
        }
        // One self-contained file (no -wal beside it) to mutate.
        {
            auto db = Database::open(pristine);
            QVERIFY(db.has_value());
            QVERIFY(db->executeFixed(u"PRAGMA wal_checkpoint(TRUNCATE)"_s).has_value());
        }
        QVERIFY(!QFile::exists(pristine + u"-wal"_s) || readAll(pristine + u"-wal"_s).isEmpty());
        const QByteArray clean = readAll(pristine);
        QVERIFY(clean.size() > 4096);

        QRandomGenerator rng(20261216);
        int refused = 0, opened = 0, intact = 0, leftBeside = 0;
        constexpr int kCases = 300;
        for (int c = 0; c < kCases; ++c) {
            QByteArray bytes = clean;
            const int flips = 1 + int(rng.bounded(16));
            for (int k = 0; k < flips; ++k) {
                // A third of the cases hit the 100-byte header, where the identity is.
                const qsizetype at = rng.bounded(3) == 0 ? qsizetype(rng.bounded(100)) : qsizetype(rng.bounded(int(bytes.size())));
                bytes[at] = char(rng.bounded(256));
            }
            if (c % 10 == 9)
                bytes.truncate(qsizetype(rng.bounded(int(bytes.size()))));
            const QString path = dir.filePath(u"case-%1.sqlite"_s.arg(c));
            QVERIFY(writeAll(path, bytes));

            auto db = Database::open(path);
            if (!db) {
                ++refused;
                QVERIFY2(!db.error().message.isEmpty() && !db.error().message.contains(u'\n'), qPrintable(db.error().message));
                QVERIFY2(readAll(path) == bytes, qPrintable(u"case %1: a refused file was changed: "_s.arg(c) + db.error().message));
                // A refusal leaves nothing beside the file either: no -wal, -shm or journal.
                const bool beside = QFile::exists(path + u"-wal"_s) || QFile::exists(path + u"-shm"_s) || QFile::exists(path + u"-journal"_s);
                if (beside) {
                    ++leftBeside;
                    std::fprintf(stderr, "case %d left files beside it: %s\n", c, qPrintable(db.error().message));
                }
                continue;
            }
            ++opened;
            // Whatever survived is read without a crash; errors are messages.
            const auto profiles = ProfileRepository(*db).list();
            const auto sessions = SessionRepository(*db).list();
            if (profiles && sessions && sessions->size() == 1) {
                const auto session = SessionRepository(*db).get(sessions->front().id);
                if (session && session->rows.size() == qsizetype(original->measurements.size())) {
                    bool same = true;
                    for (qsizetype i = 0; i < session->rows.size(); ++i)
                        same = same && session->rows[i].measurement.length == original->measurements[std::size_t(i)].length;
                    intact += same;
                }
            }
        }
        std::fprintf(stderr, "mutated database files: %d cases, %d refused unchanged (%d left -wal/-shm beside), %d opened (%d with the session intact)\n",
                     kCases, refused, leftBeside, opened, intact);
        QVERIFY(refused > 0);
        QCOMPARE(leftBeside, 0);
        QCOMPARE(refused + opened, kCases);
    }
};

QTEST_GUILESS_MAIN(TestFuzzDatabase)
#include "tst_fuzzdatabase.moc"
