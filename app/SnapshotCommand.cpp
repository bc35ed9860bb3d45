// `hybridcal snapshot --out DIR` (conventions §5). Compiled into the executable, not into
// hybridcal_cli, so that the command-line library does not depend on QtWidgets.

#include "app/Snapshot.h"
#include "cli/Commands.h"

#include "ui/Language.h"

#include <QCoreApplication>
#include <QDir>
#include <QRegularExpression>

using namespace Qt::Literals::StringLiterals;

namespace hc::app {

namespace {

cli::CommandResult runSnapshot(const cli::Arguments& args)
{
    const QString out = args.value(u"out"_s);
    if (out.isEmpty())
        return std::unexpected(cli::CommandError{u"--out needs a directory"_s});
    // The window's language, as the workstation chooses it (Settings, else the system's locale).
    const QString language = args.value(u"language"_s);
    ui::installTranslations(*QCoreApplication::instance(), language == u"system" ? QString() : language);
    std::optional<QSize> size;
    if (args.has(u"size"_s)) {
        static const QRegularExpression shape(u"^(\\d{3,5})x(\\d{3,5})$"_s);
        const auto m = shape.match(args.value(u"size"_s));
        if (!m.hasMatch())
            return std::unexpected(cli::CommandError{u"--size '%1' is not WIDTHxHEIGHT in pixels, e.g. 1024x700"_s.arg(args.value(u"size"_s))});
        size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    }
    auto files = renderSnapshots(out, size);
    if (!files)
        return std::unexpected(cli::CommandError{files.error()});
    QJsonArray list;
    for (const QString& f : *files)
        list.append(QDir::toNativeSeparators(f));
    return QJsonObject{{u"directory"_s, QDir(out).absolutePath()}, {u"files"_s, list}};
}

} // namespace

cli::CommandInfo snapshotCommand()
{
    return {{.name = u"snapshot"_s,
             .summary = u"render each main view of the window to PNG files (offscreen, on a temporary database)"_s,
             .options = {cli::requiredOption(u"out"_s, u"DIR"_s, u"the directory to write the pictures to"_s),
                         cli::valueOption(u"size"_s, u"WxH"_s, u"render every view at this size (e.g. 1024x700) instead of its own"_s),
                         cli::choiceOption(u"language"_s, {u"system"_s, u"en"_s, u"de"_s},
                                           u"the window's language (system: Settings, else the locale, e.g. LANG=de_DE.UTF-8)"_s)}},
            &runSnapshot};
}

} // namespace hc::app
