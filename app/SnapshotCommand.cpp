// `hybridcal snapshot --out DIR` (conventions §5). Compiled into the executable, not into
// hybridcal_cli, so that the command-line library does not depend on QtWidgets.

#include "cli/Commands.h"
#include "app/Snapshot.h"

#include <QDir>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

cli::CommandResult runSnapshot(const QStringList& words)
{
    QString out;
    for (int i = 0; i < words.size(); ++i) {
        if (words[i] == u"--out" && i + 1 < words.size())
            out = words[++i];
        else
            return std::unexpected(cli::CommandError{u"unexpected argument '%1' (usage: snapshot --out DIR)"_s.arg(words[i])});
    }
    if (out.isEmpty())
        return std::unexpected(cli::CommandError{u"--out DIR is required"_s});
    auto files = renderSnapshots(out);
    if (!files)
        return std::unexpected(cli::CommandError{files.error()});
    QJsonArray list;
    for (const QString& f : *files)
        list.append(QDir::toNativeSeparators(f));
    return QJsonObject{{u"directory"_s, QDir(out).absolutePath()}, {u"files"_s, list}};
}

} // namespace hc::app
