#pragma once

// The one way the tests run the executable as a user would (build/bin/hybridcal, beside the
// tests' own build/tests directory): arguments, environment and stdin in; exit code, stdout and
// stderr out; killed after a timeout.

#include <QByteArray>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace hc::test {

/// build/bin/hybridcal.
inline QString hybridcalExecutable() { return QCoreApplication::applicationDirPath() + QStringLiteral("/../bin/hybridcal"); }

struct ProcessOptions {
    /// The process's environment: by default the test's own without $HYBRIDCAL_DB, so that no
    /// test reaches the user's database.
    QProcessEnvironment environment = [] {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("HYBRIDCAL_DB"));
        return env;
    }();
    QByteArray input;        ///< written to stdin, which is then closed
    int timeoutMs = 120000;  ///< then the process is killed and the run counts as failed
    QString program = hybridcalExecutable();
};

struct ProcessResult {
    int exitCode = -1;     ///< -1: did not start, crashed or timed out
    bool timedOut = false;
    QByteArray out;        ///< stdout
    QString err;           ///< stderr

    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
    QJsonArray list() const { return QJsonDocument::fromJson(out).array(); }
    QString outText() const { return QString::fromUtf8(out); }
};

inline ProcessResult runProcess(const QStringList& arguments, const ProcessOptions& options = {})
{
    QProcess p;
    p.setProcessEnvironment(options.environment);
    p.start(options.program, arguments);
    ProcessResult r;
    if (!p.waitForStarted(options.timeoutMs)) {
        r.err = p.errorString();
        return r;
    }
    if (!options.input.isEmpty())
        p.write(options.input);
    p.closeWriteChannel();
    if (!p.waitForFinished(options.timeoutMs)) {
        r.timedOut = true;
        p.kill();
        p.waitForFinished(5000);
    } else if (p.exitStatus() == QProcess::NormalExit) {
        r.exitCode = p.exitCode();
    }
    r.out = p.readAllStandardOutput();
    r.err = QString::fromUtf8(p.readAllStandardError());
    if (r.timedOut)
        r.err += QStringLiteral("\n[timed out after %1 ms: %2]").arg(options.timeoutMs).arg(arguments.join(QLatin1Char(' ')));
    return r;
}

} // namespace hc::test
