#pragma once

// Scratch databases for the storage tests: a file in a temporary folder (SQLite) or a fresh
// database on the server of $HYBRIDCAL_TEST_PG (PostgreSQL), dropped afterwards.

#include "storage/Database.h"

#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>
#include <QCoreApplication>

#include <memory>

namespace hc::test {

inline QString testDataPath(const QString& relative)
{
    return QStringLiteral(HYBRIDCAL_TEST_DATA "/") + relative;
}

/// Rows "sqlite" and "postgresql" for a data-driven test: column "backend".
inline void addBackendRows()
{
    QTest::addColumn<QString>("backend");
    QTest::newRow("sqlite") << QStringLiteral("sqlite");
    QTest::newRow("postgresql") << QStringLiteral("postgresql");
}

class ScratchDatabase final {
public:
    explicit ScratchDatabase(const QString& backend)
    {
        if (backend == u"sqlite") {
            m_dir = std::make_unique<QTemporaryDir>();
            m_location = m_dir->filePath(QStringLiteral("hybridcal.sqlite"));
            return;
        }
        const QString server = qEnvironmentVariable("HYBRIDCAL_TEST_PG");
        if (server.isEmpty())
            return; // caller skips
        QUrl url(server);
        m_pgName = QStringLiteral("hc_test_%1_%2").arg(QCoreApplication::applicationPid()).arg(QRandomGenerator::global()->generate64() % 1000000000000ull);
        m_adminName = QStringLiteral("admin-") + m_pgName;
        {
            QSqlDatabase admin = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), m_adminName);
            admin.setHostName(url.host());
            admin.setPort(url.port(5432));
            admin.setUserName(url.userName());
            admin.setPassword(url.password());
            admin.setDatabaseName(url.path().mid(1));
            if (!admin.open())
                qFatal("cannot reach the test PostgreSQL server %s: %s", qPrintable(server), qPrintable(admin.lastError().text()));
            QSqlQuery q(admin);
            // The name is generated here from digits only, never user text.
            if (!q.exec(QStringLiteral("CREATE DATABASE ") + m_pgName))
                qFatal("cannot create a test database: %s", qPrintable(q.lastError().text()));
        }
        url.setPath(QStringLiteral("/") + m_pgName);
        m_location = url.toString();
    }
    ~ScratchDatabase()
    {
        if (!m_pgName.isEmpty()) {
            {
                QSqlDatabase admin = QSqlDatabase::database(m_adminName);
                QSqlQuery q(admin);
                q.exec(QStringLiteral("DROP DATABASE IF EXISTS ") + m_pgName + QStringLiteral(" WITH (FORCE)"));
                admin.close();
            }
            QSqlDatabase::removeDatabase(m_adminName);
        }
    }
    ScratchDatabase(const ScratchDatabase&) = delete;
    ScratchDatabase& operator=(const ScratchDatabase&) = delete;

    bool available() const { return !m_location.isEmpty(); }
    const QString& location() const { return m_location; }
    /// A folder for files next to the database (SQLite) or a temporary one.
    QString filePath(const QString& name)
    {
        if (!m_dir)
            m_dir = std::make_unique<QTemporaryDir>();
        return m_dir->filePath(name);
    }

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    QString m_location;
    QString m_pgName;
    QString m_adminName;
};

/// Whether PostgreSQL variants must run (./test.sh, CI): then a missing server fails them.
inline bool postgresRequired() { return qEnvironmentVariable("HYBRIDCAL_REQUIRE_PG") == QStringLiteral("1"); }

} // namespace hc::test

/// Declare `scratch` for the row's backend, skipping PostgreSQL rows without a server (failing
/// them when HYBRIDCAL_REQUIRE_PG=1).
#define HC_SCRATCH_DATABASE(scratch)                                                              \
    QFETCH(QString, backend);                                                                     \
    hc::test::ScratchDatabase scratch(backend);                                                   \
    if (!scratch.available()) {                                                                   \
        if (hc::test::postgresRequired())                                                         \
            QFAIL("PostgreSQL variant: HYBRIDCAL_REQUIRE_PG=1 but HYBRIDCAL_TEST_PG is not set "  \
                  "(run through scripts/postgres.sh)");                                           \
        QSKIP("PostgreSQL variant: set HYBRIDCAL_TEST_PG=postgresql://user@host:port/db (./test.sh does)"); \
    }

/// Open `location` or fail the test with the storage error.
#define HC_OPEN(var, location)                                                                    \
    auto var##Opened = hc::storage::Database::open(location);                                     \
    QVERIFY2(var##Opened.has_value(), var##Opened ? "" : qPrintable(var##Opened.error().message)); \
    hc::storage::Database& var = *var##Opened
