#include "app/ReportCommand.h"
#include "app/Snapshot.h"
#include "cli/Commands.h"

#include <QApplication>
#include <QCoreApplication>

#include <cstdio>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {
int runWorkstation(QApplication& app);
}

int main(int argc, char* argv[])
{
    QCoreApplication::setOrganizationName(u"HybridCal"_s);
    QCoreApplication::setApplicationName(u"HybridCal"_s);
    QCoreApplication::setApplicationVersion(QStringLiteral(HYBRIDCAL_VERSION));

    hc::cli::registerCommand(hc::app::snapshotCommand());
    hc::cli::registerCommand(hc::app::reportCommand());
    if (argc > 1) {
        const QString name = QString::fromLocal8Bit(argv[1]);
        if (name == u"--help" || name == u"-h" || name == u"help") {
            std::fputs(qPrintable(hc::cli::usage()), stdout);
            return 0;
        }
        if (name == u"--version") {
            std::fputs("hybridcal " HYBRIDCAL_VERSION "\n", stdout);
            return 0;
        }
        const hc::cli::CommandInfo* command = hc::cli::findCommand(name);
        if (!command) {
            std::fputs(qPrintable(u"hybridcal: unknown command '%1' (hybridcal --help lists the commands)\n"_s.arg(name)), stderr);
            return 2;
        }
        QStringList words;
        for (int i = 2; i < argc; ++i)
            words << QString::fromLocal8Bit(argv[i]);
        if (name == u"snapshot" || name == u"report") {
            // Renders widgets (the views, the report's plots) without a display.
            if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
                qputenv("QT_QPA_PLATFORM", "offscreen");
            QApplication app(argc, argv);
            return hc::cli::runCommand(*command, words);
        }
        QCoreApplication app(argc, argv);
        return hc::cli::runCommand(*command, words);
    }
    QApplication app(argc, argv);
    return hc::app::runWorkstation(app);
}
