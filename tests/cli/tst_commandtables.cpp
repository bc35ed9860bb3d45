// Every command's option table is both what its parser accepts and what `hybridcal CMD --help`
// prints: for every registered command the executable's help lists exactly the table's options,
// and the executable accepts each of them (in both `--opt value` and `--opt=value` form, with
// values starting with '-') and refuses one that is not in the table.

#include "app/ReportCommand.h"
#include "app/Snapshot.h"
#include "cli/Commands.h"
#include "solver/Planning.h"
#include "tests/ProcessRunner.h"

#include <QRegularExpression>
#include <QSet>
#include <QTest>

using namespace hc;
using namespace Qt::Literals::StringLiterals;

namespace {

/// The options the help's option list documents (lines `  --name …`).
QStringList documentedOptions(const QString& help)
{
    QStringList names;
    const QRegularExpression line(u"^  (?:-h, )?--([a-z0-9-]+)"_s, QRegularExpression::MultilineOption);
    for (auto it = line.globalMatch(help); it.hasNext();)
        names << it.next().captured(1);
    return names;
}

/// Words that give every option of the table, and then more positionals than the command takes,
/// so that parsing has to accept every option and the command itself never runs.
QStringList everyOption(const cli::CommandSpec& spec, bool joined)
{
    QStringList words;
    for (const cli::OptionSpec& o : spec.options) {
        if (o.isFlag()) {
            words << u"--"_s + o.name;
            continue;
        }
        // A choice must be one of its values; anything else is text at this stage, and may start with '-'.
        const QString value = o.choices.isEmpty() ? u"-1"_s : o.choices.back();
        if (joined)
            words << u"--%1=%2"_s.arg(o.name, value);
        else
            words << u"--"_s + o.name << value;
    }
    return words;
}

QStringList surplus(const cli::CommandSpec& spec)
{
    QStringList words{u"surplus-1"_s};
    if (!spec.positional.isEmpty())
        words << u"surplus-2"_s;
    return words;
}

QString firstSurplus(const cli::CommandSpec& spec) { return spec.positional.isEmpty() ? u"surplus-1"_s : u"surplus-2"_s; }

} // namespace

class TestCommandTables final : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void topLevelHelpListsEveryCommand();
    void helpAndParsingFollowTheTable_data();
    void helpAndParsingFollowTheTable();
    void defaultsComeFromTheTable();
    void onlyRepeatableOptionsRepeat();
};

void TestCommandTables::initTestCase()
{
    QVERIFY2(QFile::exists(test::hybridcalExecutable()), qPrintable(test::hybridcalExecutable()));
    // As main() does: the executable's own command.
    cli::registerCommand(app::snapshotCommand());
    cli::registerCommand(app::reportCommand());
}

void TestCommandTables::topLevelHelpListsEveryCommand()
{
    const test::ProcessResult r = test::runProcess({u"--help"_s});
    QCOMPARE(r.exitCode, 0);
    const QString help = r.outText();
    const QStringList lines = help.section(u"Commands:\n"_s, 1).split(u'\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), cli::commandTable().size());
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const cli::CommandSpec& spec = cli::commandTable()[i].spec;
        QCOMPARE(lines[i].simplified(), u"%1 %2"_s.arg(spec.name, spec.summary).simplified());
        QVERIFY2(!spec.summary.isEmpty() && !spec.summary.contains(u'\n'), qPrintable(spec.name));
    }
}

void TestCommandTables::helpAndParsingFollowTheTable_data()
{
    QTest::addColumn<QString>("command");
    for (const cli::CommandInfo& c : cli::commandTable())
        QTest::newRow(qPrintable(c.spec.name)) << c.spec.name;
}

void TestCommandTables::helpAndParsingFollowTheTable()
{
    QFETCH(QString, command);
    const cli::CommandInfo* info = cli::findCommand(command);
    QVERIFY(info);
    const cli::CommandSpec& spec = info->spec;
    QVERIFY2(!spec.options.isEmpty(), "every command has options");

    // The help lists exactly the table's options, each with its value name, in the synopsis and
    // in the option list.
    const test::ProcessResult help = test::runProcess({command, u"--help"_s});
    QCOMPARE(help.exitCode, 0);
    const QString text = help.outText();
    QCOMPARE(text, cli::helpText(spec));
    const QString usage = text.section(u'\n', 0, 0);
    QStringList declared;
    for (const cli::OptionSpec& o : spec.options) {
        declared << o.name;
        const QString column = o.isFlag() ? u"--"_s + o.name : u"--%1 %2"_s.arg(o.name, o.valueName);
        QVERIFY2(usage.contains(column), qPrintable(u"the synopsis lacks "_s + column));
        QVERIFY2(text.contains(u"\n  %1  "_s.arg(column)), qPrintable(u"the option list lacks "_s + column));
        QVERIFY2(!o.description.isEmpty(), qPrintable(o.name));
        if (!o.defaultValue.isEmpty())
            QVERIFY2(text.contains(u"(default %1)"_s.arg(o.defaultValue)), qPrintable(o.name));
        for (const QString& choice : o.choices)
            QVERIFY2(usage.contains(choice), qPrintable(choice));
    }
    QCOMPARE(documentedOptions(text), declared + QStringList{u"help"_s});

    // The parser accepts every declared option, in both forms: what refuses the line is the
    // surplus positional, after all the options were read.
    for (const bool joined : {false, true}) {
        const test::ProcessResult r = test::runProcess(QStringList{command} + everyOption(spec, joined) + surplus(spec));
        QCOMPARE(r.exitCode, 2);
        // (snapshot's QApplication may say something about the platform first)
        QVERIFY2(r.err.endsWith(u"hybridcal %1: unexpected argument '%2'\n"_s.arg(command, firstSurplus(spec))), qPrintable(r.err));
        QVERIFY(r.out.isEmpty());
    }
    // … and refuses one the table does not declare, naming the table's options as the known ones.
    const test::ProcessResult unknown = test::runProcess({command, u"--not-in-the-table"_s, u"1"_s});
    QCOMPARE(unknown.exitCode, 2);
    QStringList known;
    for (const QString& name : declared)
        known << u"--"_s + name;
    const QString refusal = u"hybridcal %1: unknown option --not-in-the-table (known: %2)\n"_s.arg(command, known.join(u", "));
    QVERIFY2(unknown.err.endsWith(refusal), qPrintable(unknown.err));
}

void TestCommandTables::defaultsComeFromTheTable()
{
    const cli::CommandInfo* simulate = cli::findCommand(u"simulate"_s);
    QVERIFY(simulate);
    const auto args = cli::Arguments::parse(simulate->spec, {u"--errors"_s, u"paper"_s, u"--out"_s, u"s.csv"_s, u"--radius=-2"_s});
    QVERIFY2(args, qPrintable(args ? QString() : args.error().message));
    QVERIFY(!args->has(u"points"_s));
    QCOMPARE(args->value(u"points"_s), simulate->spec.option(u"points"_s)->defaultValue);
    QCOMPARE(*args->integer(u"points"_s), solver::PlanOptions{}.points);
    const auto centre = args->numbers(u"centre"_s, 3);
    QVERIFY(centre);
    QCOMPARE(Eigen::Vector3d(*centre), solver::PlanOptions{}.centre);
    QVERIFY(args->has(u"radius"_s));
    // The range a refusal names is the one the help prints.
    QCOMPARE(args->number(u"radius"_s).error().message, u"--radius -2 is outside [0.001, 1000]"_s);
    QVERIFY(cli::helpText(simulate->spec).contains(u"  ball-bar length [0.001, 1000] (default 150)\n"_s));
    QVERIFY(cli::helpText(simulate->spec).contains(u"  measurement poses [20, 2000] (default 32)\n"_s));
    QCOMPARE(args->value(u"plan"_s), u"paper"_s);
}

void TestCommandTables::onlyRepeatableOptionsRepeat()
{
    // `assemble --ballbar-log` (one log per bar, in program order) is the repeatable option: its
    // values in the order given, the help says so; any other option given twice is refused.
    const cli::CommandInfo* assemble = cli::findCommand(u"assemble"_s);
    QVERIFY(assemble);
    const cli::OptionSpec* logs = assemble->spec.option(u"ballbar-log"_s);
    QVERIFY(logs && logs->repeatable && logs->required);
    const QStringList base{u"--machine-log"_s, u"m.csv"_s, u"--centre"_s, u"0,0,1500"_s, u"--out"_s, u"s.csv"_s};
    const auto args = cli::Arguments::parse(assemble->spec, base + QStringList{u"--ballbar-log"_s, u"b-100.csv"_s,
                                                                                u"--ballbar-log=b-300.csv"_s});
    QVERIFY2(args, qPrintable(args ? QString() : args.error().message));
    QCOMPARE(args->values(u"ballbar-log"_s), (QStringList{u"b-100.csv"_s, u"b-300.csv"_s}));
    const auto one = cli::Arguments::parse(assemble->spec, base + QStringList{u"--ballbar-log"_s, u"b.csv"_s});
    QVERIFY(one);
    QCOMPARE(one->values(u"ballbar-log"_s), QStringList{u"b.csv"_s});
    QVERIFY(cli::helpText(assemble->spec).contains(u"(may be repeated)"_s));
    const auto twice = cli::Arguments::parse(assemble->spec, base + QStringList{u"--ballbar-log"_s, u"b.csv"_s, u"--out"_s, u"t.csv"_s});
    QVERIFY(!twice);
    QCOMPARE(twice.error().message, u"option --out given twice"_s);
    int repeatable = 0;
    for (const cli::CommandInfo& c : cli::commandTable())
        for (const cli::OptionSpec& o : c.spec.options)
            repeatable += o.repeatable;
    QCOMPARE(repeatable, 1);
    // simulate-recordings on several bars: --out-ballbar names one file per bar with {bar}.
    const cli::CommandInfo* simulate = cli::findCommand(u"simulate-recordings"_s);
    QVERIFY(simulate);
    QVERIFY(simulate->spec.option(u"out-ballbar"_s)->description.contains(u"{bar}"_s));
    QVERIFY(!simulate->spec.option(u"bar-mm"_s)->required);
}

QTEST_GUILESS_MAIN(TestCommandTables)
#include "tst_commandtables.moc"
