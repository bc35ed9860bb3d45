// The window in German (LANG=de_DE.UTF-8): the translation is complete and consistent, the
// window's texts come out of it (so the contexts in the code match the .ts), the help pages
// exist in both languages with working links, and the icons load from the resources.

#include "storage/Database.h"
#include "storage/ProfileRepository.h"
#include "ui/HelpBrowser.h"
#include "ui/Icons.h"
#include "ui/Language.h"
#include "ui/ParameterText.h"
#include "ui/SolverText.h"
#include "ui/MainWindow.h"
#include "ui/wizard/CalibrationWizard.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDirIterator>
#include <QFile>
#include <QGroupBox>
#include <QHash>
#include <QLabel>
#include <QMenuBar>
#include <QPointer>
#include <QRegularExpression>
#include <QUrl>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QWizardPage>
#include <QXmlStreamReader>

#include <cstdlib>

using namespace Qt::Literals::StringLiterals;

namespace {

struct Message {
    QString context, source, translation;
    bool finished = true;
};

QList<Message> readTs(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        qFatal("cannot read %s", qPrintable(path));
    QXmlStreamReader xml(&file);
    QList<Message> messages;
    QString context;
    Message current;
    bool numerus = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (!xml.isStartElement())
            continue;
        if (xml.name() == u"name")
            context = xml.readElementText();
        else if (xml.name() == u"message") {
            current = Message{context, {}, {}, true};
            numerus = xml.attributes().value(u"numerus"_s) == u"yes";
        }
        else if (xml.name() == u"source")
            current.source = xml.readElementText();
        else if (xml.name() == u"translation" && numerus) {
            // One message per plural form, each checked against the source.
            current.finished = xml.attributes().value(u"type"_s).isEmpty();
            while (xml.readNextStartElement()) {
                current.translation = xml.readElementText();
                messages << current;
            }
        } else if (xml.name() == u"translation") {
            current.finished = xml.attributes().value(u"type"_s).isEmpty();
            current.translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
            messages << current;
        }
    }
    if (xml.hasError())
        qFatal("%s: %s", qPrintable(path), qPrintable(xml.errorString()));
    return messages;
}

QSet<QString> placeholders(const QString& text)
{
    QSet<QString> set;
    static const QRegularExpression re(u"%L?\\d+|%n"_s);
    for (auto it = re.globalMatch(text); it.hasNext();)
        set << it.next().captured();
    return set;
}

QStringList tags(const QString& text)
{
    QStringList list;
    static const QRegularExpression re(u"</?([a-zA-Z]+)"_s);
    for (auto it = re.globalMatch(text); it.hasNext();)
        list << it.next().captured();
    list.sort();
    return list;
}

const QString kTs = QStringLiteral(HYBRIDCAL_SOURCE_DIR "/resources/translations/hybridcal_de.ts");
const QString kEnglishTs = QStringLiteral(HYBRIDCAL_SOURCE_DIR "/resources/translations/hybridcal_en.ts");

/// Every visible text of `root`'s widgets and actions.
QStringList visibleTexts(QWidget* root)
{
    QStringList texts{root->windowTitle()};
    for (auto* label : root->findChildren<QLabel*>())
        texts << label->text();
    for (auto* button : root->findChildren<QAbstractButton*>())
        texts << button->text();
    for (auto* box : root->findChildren<QGroupBox*>())
        texts << box->title();
    for (auto* action : root->findChildren<QAction*>())
        texts << action->text();
    for (auto* page : root->findChildren<QWizardPage*>())
        texts << page->title() << page->subTitle();
    texts.removeAll(QString());
    return texts;
}

} // namespace

class TestLanguage final : public QObject {
    Q_OBJECT
private slots:
    void translationIsCompleteAndConsistent()
    {
        const QList<Message> messages = readTs(kTs);
        QVERIFY2(messages.size() > 300, qPrintable(QString::number(messages.size())));
        for (const Message& m : messages) {
            const QString where = u"[%1] \"%2\""_s.arg(m.context, m.source.left(60));
            QVERIFY2(m.finished && !m.translation.isEmpty(), qPrintable(where + u" is not translated"_s));
            QVERIFY2(placeholders(m.source) == placeholders(m.translation), qPrintable(where + u": placeholders differ"_s));
            QVERIFY2(tags(m.source) == tags(m.translation), qPrintable(where + u": HTML tags differ"_s));
            QVERIFY2(m.source.count(u'&') - m.source.count(u"&&"_s) * 2 <= 1 || m.source.contains(u';'),
                     qPrintable(where + u": more than one mnemonic"_s));
            // lupdate writes the context it sees in the code; a context without the namespace means
            // it misread a declaration, and the code will look under another context at run time.
            QVERIFY2(m.context.startsWith(u"hc::"_s), qPrintable(where + u": context without namespace"_s));
        }
    }

    void systemLocaleGermanGivesAGermanWindow()
    {
        // main() below set LANG=de_DE.UTF-8 before the application started.
        QCOMPARE(hc::ui::installTranslations(*qApp), u"de"_s);
        QCOMPARE(hc::ui::currentLanguage(), u"de"_s);
        QCOMPARE(QCoreApplication::translate("hc::ui::MainWindow", "&File"), u"&Datei"_s);

        // Every English text that has a German translation must not show up in the window: a
        // string that still appears in English was looked up under a context the .ts lacks.
        QSet<QString> english;
        for (const Message& m : readTs(kTs))
            if (m.translation != m.source && !m.source.contains(u'%'))
                english << m.source;
        QTemporaryDir dir;
        hc::ui::MainWindow window(dir.filePath(u"de.sqlite"_s));
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QStringList untranslated;
        QStringList shown = visibleTexts(&window);
        for (QAction* menu : window.menuBar()->actions())
            shown << menu->text();
        QVERIFY(shown.contains(u"&Datei"_s));
        QVERIFY(shown.contains(u"&Hilfe"_s));

        // The wizard's pages, each visited.
        hc::ui::CalibrationWizard wizard(window.profilesModel()->records(), window.database(), &window);
        wizard.show();
        for (int id : wizard.pageIds())
            shown << visibleTexts(wizard.page(id));
        shown << visibleTexts(&wizard);
        for (const QString& text : shown)
            if (english.contains(text))
                untranslated << text;
        QVERIFY2(untranslated.isEmpty(), qPrintable(u"still English: "_s + untranslated.join(u" | "_s)));
        // Qt's own buttons too, from the system's qtbase_de.qm.
        QCOMPARE(wizard.buttonText(QWizard::CancelButton), u"Abbrechen"_s);
    }

    void parameterMeaningsTranslated()
    {
        QVERIFY2(hc::ui::everyParameterMeaningTranslatable(), "a meaning in model/ErrorParameters.cpp is missing from ui/ParameterText.cpp");
        for (const auto& info : hc::model::parameterCatalogue()) {
            const QString shown = hc::ui::parameterMeaning(info);
            QVERIFY2(shown != QString::fromUtf8(info.meaning.data(), qsizetype(info.meaning.size())),
                     qPrintable(u"not translated: "_s + shown));
        }
    }

    void solverFindingsAndTerminationsTranslated()
    {
        // The solver returns its findings as data; the window words each kind in German, while
        // solver::describe keeps the English of the CLI (and of summary.message).
        using hc::solver::Finding;
        using hc::solver::Termination;
        QCOMPARE(hc::ui::currentLanguage(), u"de"_s);
        hc::solver::CalibrationSummary summary;
        summary.stage1.rank = 18;
        summary.stage1.parameters = 26;
        summary.stage1.residualRmsUm = 0.25;
        summary.stage2.rank = 20;
        summary.stage2.parameters = 21;
        summary.stage2.residualRmsUm = 0.5;
        summary.stage2.termination = Termination::Convergence;
        QList<Finding> findings;
        findings << Finding{.kind = Finding::Kind::Summary};
        findings << Finding{.kind = Finding::Kind::Cancelled, .stage = 0} << Finding{.kind = Finding::Kind::Cancelled, .stage = 2};
        findings << Finding{.kind = Finding::Kind::StageFailed, .stage = 1, .termination = Termination::NoConvergence, .detail = "Maximum number of iterations reached."};
        findings << Finding{.kind = Finding::Kind::Degenerate, .stage = 2, .rank = 17, .expectedRank = 20, .parameters = 21};
        findings << Finding{.kind = Finding::Kind::ResidualsHigh, .stage = 1, .magnitude = 812.5, .rows = {3, 27}};
        findings << Finding{.kind = Finding::Kind::ResidualsHigh, .stage = 2, .magnitude = 91.0};
        Finding estimate{.kind = Finding::Kind::EstimateImplausible, .magnitude = 4742, .limit = 2000};
        estimate.parameter = "u2z";
        estimate.unit = hc::model::ParameterUnit::Arcsec;
        Finding sigma = estimate;
        sigma.kind = Finding::Kind::SigmaImplausible;
        findings << estimate << sigma;
        Finding centre{.kind = Finding::Kind::CentreOff, .magnitude = 50.0, .axis = 2};
        centre.found = {0, 0, 450.0};
        centre.nominal = {0, 0, 400.0};
        Finding centreOblique = centre;
        centreOblique.axis = -1;
        centreOblique.offset = {30, 40, 0};
        findings << centre << centreOblique;
        for (const auto channel : {Finding::Channel::Length, Finding::Channel::Actuators, Finding::Channel::Both})
            findings << Finding{.kind = Finding::Kind::InconsistentPose, .pose = 27, .magnitude = 34.0, .channel = channel, .actuator = 1};
        // The input refusals (options, session check, excluded rows), each kind and variant.
        using Option = Finding::Option;
        for (const auto option : {Option::MaxIterations, Option::RankTolerance, Option::LossScale, Option::OutlierThreshold, Option::LengthTolerance})
            findings << Finding{.kind = Finding::Kind::OptionInvalid, .magnitude = 0.5, .option = option};
        findings << Finding{.kind = Finding::Kind::RowNotInSession, .pose = 99, .count = 32} << Finding{.kind = Finding::Kind::NoCentre};
        findings << Finding{.kind = Finding::Kind::TooFewPoses, .count = 12, .minimum = 19}
                 << Finding{.kind = Finding::Kind::TooFewPoses, .count = 18, .excluded = 14, .minimum = 19};
        findings << Finding{.kind = Finding::Kind::NotFinite, .pose = 6} << Finding{.kind = Finding::Kind::LengthNotPositive, .pose = 2, .magnitude = -1};
        findings << Finding{.kind = Finding::Kind::EncoderBeyondTurn, .pose = 3, .magnitude = 400, .axis = 3}
                 << Finding{.kind = Finding::Kind::TravelUnreal, .pose = 3, .magnitude = 6000}
                 << Finding{.kind = Finding::Kind::ActuatorUnreal, .pose = 3, .magnitude = 1e6, .actuator = 0};
        for (const bool median : {false, true})
            findings << Finding{.kind = Finding::Kind::LengthOff, .pose = 8, .magnitude = 300.0, .limit = 5.0, .reference = 150.0, .medianReference = median};
        findings << Finding{.kind = Finding::Kind::DuplicatePose, .rows = {4, 10}};
        QSet<QString> refusals;
        for (const Finding& f : findings)
            if (f.refusesInput())
                refusals << hc::ui::findingText(f, summary);
        QCOMPARE(refusals.size(), 17); // each refusal has its own words
        // The row, the numbers in German notation and the reference survive the translation.
        const Finding off{.kind = Finding::Kind::LengthOff, .pose = 8, .magnitude = 300.5, .limit = 5.0, .reference = 150.0, .medianReference = true};
        QCOMPARE(hc::ui::findingText(off, summary), u"Messung 8: die Kugelstablänge 300,500000 mm weicht um 150,500 mm vom Median der Längen "
                                                     "150,000 mm ab (mehr als 5 mm): falscher Stab oder ein Ablesefehler"_s);
        QCOMPARE(hc::ui::findingText(Finding{.kind = Finding::Kind::RowNotInSession, .pose = 99, .count = 32}, summary),
                 u"Zeile 99 kann nicht ausgelassen werden: die Sitzung hat die Zeilen 1 bis 32"_s);
        for (const Finding& f : findings) {
            const QString english = QString::fromStdString(hc::solver::describe(f, summary));
            const QString german = hc::ui::findingText(f, summary);
            QVERIFY2(!german.isEmpty() && german != english, qPrintable(u"not translated: "_s + english));
        }
        // Numbers in the German notation; the pose and the channel survive the translation.
        const Finding pose{.kind = Finding::Kind::InconsistentPose, .pose = 27, .magnitude = 34.5, .channel = Finding::Channel::Length};
        QVERIFY2(hc::ui::findingText(pose, summary).contains(u"Pose 27"_s), qPrintable(hc::ui::findingText(pose, summary)));
        QVERIFY2(hc::ui::findingText(pose, summary).contains(u"34,5 µm"_s), qPrintable(hc::ui::findingText(pose, summary)));
        summary.findings = {pose, pose};
        QCOMPARE(hc::ui::summaryMessage(summary), hc::ui::findingText(pose, summary) + u"; "_s + hc::ui::findingText(pose, summary));
        QSet<QString> words;
        for (const auto t : {Termination::Convergence, Termination::NoConvergence, Termination::Failure, Termination::UserSuccess,
                             Termination::UserFailure, Termination::Cancelled}) {
            const QString word = hc::ui::terminationText(t);
            QVERIFY2(!word.isEmpty() && word != QString::fromLatin1(hc::solver::terminationName(t)), qPrintable(word));
            words << word;
        }
        QCOMPARE(words.size(), 6); // one word for each way a solve ends
        QCOMPARE(hc::ui::terminationText(Termination::Convergence), u"konvergiert"_s);

        // Ceres' known words come in German; any other stay in parentheses after a German sentence.
        Finding failed{.kind = Finding::Kind::StageFailed, .stage = 1, .termination = Termination::NoConvergence,
                       .detail = "Maximum number of iterations reached. Number of iterations: 50."};
        const QString stage1 = u"Stufe 1 (serielle Kette und Mittelpunkt) gescheitert"_s;
        QCOMPARE(hc::ui::findingText(failed, summary),
                 stage1 + u" (Iterationsgrenze ohne Konvergenz erreicht): die Höchstzahl der Iterationen ist erreicht"_s);
        failed.termination = Termination::Failure;
        failed.detail = "Terminating: Residual and Jacobian evaluation failed.";
        QCOMPARE(hc::ui::findingText(failed, summary),
                 stage1 + u" (Fehler des Solvers): die Residuen oder die Jacobi-Matrix ließen sich nicht auswerten"_s);
        failed.detail = "Numerical failure in the Cholesky factorization.";
        QCOMPARE(hc::ui::findingText(failed, summary),
                 stage1 + u" (Fehler des Solvers; Meldung des Solvers: Numerical failure in the Cholesky factorization.)"_s);
        failed.detail.clear();
        QCOMPARE(hc::ui::findingText(failed, summary), stage1 + u" (Fehler des Solvers)"_s);
    }

    void helpPagesInBothLanguagesWithWorkingLinks()
    {
        (void)hc::ui::iconResourcePath(hc::ui::IconKind::Application); // the ui resources
        QStringList english;
        for (QDirIterator it(u":/help/en"_s); it.hasNext();)
            english << QFileInfo(it.next()).fileName();
        QVERIFY(english.contains(u"index.html"_s));
        QVERIFY(english.size() >= 7);
        QStringList german;
        for (QDirIterator it(u":/help/de"_s); it.hasNext();)
            german << QFileInfo(it.next()).fileName();
        english.sort();
        german.sort();
        QCOMPARE(german, english); // every page in both languages
        const auto read = [](const QString& path) {
            QFile file(path);
            return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
        };
        const auto hasAnchor = [](const QString& html, const QString& anchor) {
            return html.contains(u"name=\"%1\""_s.arg(anchor)) || html.contains(u"id=\"%1\""_s.arg(anchor));
        };
        // Every link resolves: the page exists in the same language and so does its section.
        static const QRegularExpression href(u"href=\"([^\"#]*)(?:#([^\"]+))?\""_s);
        static const QRegularExpression tag(u"<[^>]*>"_s);
        for (const QString& language : {u"en"_s, u"de"_s}) {
            qsizetype words = 0;
            QSet<QString> linked{u"index.html"_s};
            for (const QString& page : english) {
                const QString path = u":/help/%1/%2"_s.arg(language, page);
                const QString html = read(path);
                QVERIFY2(!html.isEmpty(), qPrintable(path + u" is missing"_s));
                QVERIFY2(html.contains(u"<h1>"_s), qPrintable(path));
                words += QString(html).remove(tag).split(QRegularExpression(u"\\s+"_s), Qt::SkipEmptyParts).size();
                for (auto m = href.globalMatch(html); m.hasNext();) {
                    const auto match = m.next();
                    const QString target = match.captured(1).isEmpty() ? page : match.captured(1);
                    const QString targetHtml = read(u":/help/%1/%2"_s.arg(language, target));
                    QVERIFY2(!targetHtml.isEmpty(), qPrintable(path + u" links to a missing "_s + target));
                    if (!match.captured(2).isEmpty())
                        QVERIFY2(hasAnchor(targetHtml, match.captured(2)),
                                 qPrintable(path + u" links to a missing section "_s + target + u'#' + match.captured(2)));
                    linked.insert(target);
                }
            }
            // Every page is reachable, and the manual is a manual (the workflow, each figure,
            // the records, the command line), not a page of notes.
            QCOMPARE(linked, QSet<QString>(english.begin(), english.end()));
            QVERIFY2(words >= 2500, qPrintable(u"%1: only %2 words"_s.arg(language).arg(words)));
            const QString workflow = read(u":/help/%1/workflow.html"_s.arg(language));
            for (const QString& step : {u"setup"_s, u"plan"_s, u"program"_s, u"measure"_s, u"identify"_s, u"review"_s, u"verify"_s, u"save"_s,
                                        u"compensate"_s})
                QVERIFY2(hasAnchor(workflow, step), qPrintable(language + u": the workflow has no section "_s + step));
            const QString figures = read(u":/help/%1/figures.html"_s.arg(language));
            for (const QString& section : {u"observability"_s, u"prediction"_s, u"identification"_s, u"iso"_s, u"diagnostics"_s, u"plane"_s, u"axes"_s})
                QVERIFY2(hasAnchor(figures, section), qPrintable(language + u": the figures have no section "_s + section));
            for (const QString& figure : {u"O1"_s, u"O2"_s, u"O3"_s, u"O4"_s, u"O5"_s, u"G(b)"_s, u"<td>H</td>"_s, u"F max"_s})
                QVERIFY2(figures.contains(figure), qPrintable(language + u": the figures do not explain "_s + figure));
        }
        // Each wizard page's context help names a section that exists, in both languages.
        for (int id = hc::ui::CalibrationWizard::Setup; id <= hc::ui::CalibrationWizard::Save; ++id) {
            const QString topic = hc::ui::CalibrationWizard::helpTopic(id);
            const QString file = topic.section(u'#', 0, 0), anchor = topic.section(u'#', 1);
            QVERIFY2(!anchor.isEmpty(), qPrintable(topic));
            for (const QString& language : {u"en"_s, u"de"_s})
                QVERIFY2(hasAnchor(read(u":/help/%1/%2"_s.arg(language, file)), anchor), qPrintable(language + u": "_s + topic));
        }
        hc::ui::HelpBrowser browser(u"workflow.html"_s);
        QVERIFY(browser.browser()->toPlainText().contains(u"Schritt für Schritt"_s)); // German, as installed
        QCOMPARE(hc::ui::helpPageUrl(u"workflow.html#plan"_s), QUrl(u"qrc:/help/de/workflow.html#plan"_s));
    }

    void wizardHelpOpensThePagesSection()
    {
        QTemporaryDir dir;
        auto db = hc::storage::Database::open(dir.filePath(u"help.sqlite"_s));
        QVERIFY(db.has_value());
        auto profiles = hc::storage::ProfileRepository(*db).list();
        QVERIFY(profiles.has_value() && !profiles->isEmpty());
        hc::ui::CalibrationWizard wizard(*profiles, &*db);
        wizard.show();
        QVERIFY(QTest::qWaitForWindowExposed(&wizard));
        QAbstractButton* help = wizard.button(QWizard::HelpButton);
        QVERIFY(help && help->isVisible());
        QCOMPARE(help->text(), u"&Hilfe"_s);
        QTest::mouseClick(help, Qt::LeftButton);
        QTRY_VERIFY(wizard.helpBrowser() && wizard.helpBrowser()->isVisible());
        QCOMPARE(wizard.helpBrowser()->browser()->source(), QUrl(u"qrc:/help/de/workflow.html#setup"_s));
        QVERIFY(wizard.helpBrowser()->browser()->toPlainText().contains(u"Einrichtung"_s));
        // F1 on another page: the same window, at that page's section.
        QPointer<hc::ui::HelpBrowser> first = wizard.helpBrowser();
        wizard.next();
        QCOMPARE(wizard.currentId(), int(hc::ui::CalibrationWizard::Plan));
        wizard.activateWindow();
        QTest::keyClick(&wizard, Qt::Key_F1);
        QTRY_COMPARE(wizard.helpBrowser()->browser()->source(), QUrl(u"qrc:/help/de/workflow.html#plan"_s));
        QCOMPARE(wizard.helpBrowser(), first.data());
    }

    void iconsLoadFromTheResources()
    {
        for (auto kind : {hc::ui::IconKind::OpenDatabase, hc::ui::IconKind::ImportSession, hc::ui::IconKind::ImportTrace,
                          hc::ui::IconKind::Calibrate, hc::ui::IconKind::Reload, hc::ui::IconKind::ExportPng,
                          hc::ui::IconKind::ExportPdf, hc::ui::IconKind::Application}) {
            const QString path = hc::ui::iconResourcePath(kind);
            QVERIFY2(QFile::exists(path), qPrintable(path));
            // Rendered (the SVG icon engine is installed) and not blank.
            const QImage image = QIcon(path).pixmap(32, 32).toImage();
            QVERIFY2(!image.isNull(), qPrintable(path + u" does not render (is libqt6svg6 installed?)"_s));
            int inked = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x)
                    inked += qAlpha(image.pixel(x, y)) > 0;
            QVERIFY2(inked > 40, qPrintable(path + u": %1 pixels drawn"_s.arg(inked)));
        }
    }

    void englishPluralsFromTheEnglishTranslation()
    {
        // hybridcal_en.ts holds the plural forms of every %n string, singular and plural each.
        QSet<QString> german, english;
        for (const Message& m : readTs(kTs))
            if (m.source.contains(u"%n"_s))
                german << m.context + u'|' + m.source;
        QHash<QString, QStringList> forms;
        for (const Message& m : readTs(kEnglishTs)) {
            const QString where = u"[%1] \"%2\""_s.arg(m.context, m.source.left(60));
            QVERIFY2(m.finished && m.translation.contains(u"%n"_s), qPrintable(where + u": a form without %n"_s));
            QCOMPARE(placeholders(m.translation), placeholders(m.source));
            forms[m.context + u'|' + m.source] << m.translation;
            english << m.context + u'|' + m.source;
        }
        QCOMPARE(english, german);
        for (auto it = forms.cbegin(); it != forms.cend(); ++it) {
            QCOMPARE(it.value().size(), 2);
            // "(s)" is what the forms are for; "%n left out" is the same in both.
            QVERIFY2(!it.value()[0].contains(u"(s)"_s) && !it.value()[1].contains(u"(s)"_s), qPrintable(it.key()));
            if (it.key().contains(u"(s)"_s) || it.key().contains(u"%n combinations"_s))
                QVERIFY2(it.value()[0] != it.value()[1], qPrintable(it.key() + u": singular and plural alike"_s));
        }

        // The English window: "1 pose", not "1 pose(s)"; German again afterwards.
        QCOMPARE(hc::ui::installTranslations(*qApp, u"en"_s), u"en"_s);
        QCOMPARE(QCoreApplication::translate("hc::ui::ManualLengthsPanel", "%n pose(s) taken.", nullptr, 1), u"1 pose taken."_s);
        QCOMPARE(QCoreApplication::translate("hc::ui::ManualLengthsPanel", "%n pose(s) taken.", nullptr, 3), u"3 poses taken."_s);
        QCOMPARE(QCoreApplication::translate("hc::ui::MainWindow", "&File"), u"&File"_s); // no German left installed
        QCOMPARE(hc::ui::installTranslations(*qApp, u"de"_s), u"de"_s);
        QCOMPARE(QCoreApplication::translate("hc::ui::MainWindow", "&File"), u"&Datei"_s);
        QVERIFY(QCoreApplication::translate("hc::ui::ManualLengthsPanel", "%n pose(s) taken.", nullptr, 1) != u"1 pose taken."_s);
    }
};

int main(int argc, char* argv[])
{
    // As a German user starts it: the system locale decides, no setting overrides it.
    qputenv("LANG", "de_DE.UTF-8");
    qputenv("LC_ALL", "de_DE.UTF-8");
    qputenv("XDG_CONFIG_HOME", QByteArray(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/hybridcal-tst-language-config");
    QApplication app(argc, argv);
    app.setOrganizationName(u"HybridCalTest"_s);
    app.setApplicationName(u"tst_language"_s);
    hc::ui::setLanguageSetting({});
    TestLanguage test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "tst_language.moc"
