#pragma once

#include <QFuture>
#include <QObject>
#include <QString>

namespace hc::core {

/// A file to import into the database at `databaseLocation` (an SQLite file or a
/// postgresql:// URL): a measurement session or a circular-test trace.
struct ImportJobParams {
    enum class Kind { Session, Trace };
    Kind kind = Kind::Session;
    QString databaseLocation;
    QString path;
    qint64 profileId = 0;
};

struct ImportJobResult {
    qint64 id = 0;       ///< the new session or circular test
    int rows = 0;        ///< measurements or samples
    QString fileName;
};

/// An import on a worker thread with its own database connection (each thread its own named
/// connection), so that a 200 000-sample trace never stalls the window. The result or the
/// reason arrives as a queued signal; the import is one transaction, so a refused file changes
/// nothing.
class ImportJob final : public QObject {
    Q_OBJECT
public:
    explicit ImportJob(ImportJobParams params, QObject* parent = nullptr);
    ~ImportJob() override;

    void start();
    bool isRunning() const { return m_running; }
    void wait();

signals:
    void finished(const hc::core::ImportJobResult& result);
    void failed(const QString& message);

private:
    ImportJobParams m_params;
    QFuture<void> m_future;
    bool m_running = false;
};

} // namespace hc::core
