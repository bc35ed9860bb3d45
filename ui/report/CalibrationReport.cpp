#include "ui/report/CalibrationReport.h"

#include "ui/CircularReportViewer.h"
#include "ui/DiagnosticsModel.h"
#include "ui/ParameterText.h"
#include "ui/SolverText.h"
#include "ui/records/CalibrationsPage.h"
#include "ui/records/RecordFormat.h"
#include "ui/report/ReportLayout.h"
#include "ui/report/ReportPlots.h"
#include "ui/wizard/WizardSupport.h"

#include "model/ErrorParameters.h"
#include "solver/Tolerances.h"
#include "storage/AtomicFile.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

/// The report's own translation context (lupdate reads it from the macro).
struct ReportText {
    Q_DECLARE_TR_FUNCTIONS(hc::ui::CalibrationReport)
};

const QColor kWarning(176, 0, 32);

QString number(double value, int decimals) { return QLocale().toString(value, 'f', decimals); }

/// One identification stage as the stored report (conventions §5) gives it.
struct StageText {
    bool present = false;
    int parameters = 0, measurements = 0, rank = 0, iterations = 0;
    double residualRmsUm = 0;
    QString termination;
    std::vector<std::vector<solver::WeightedName>> unidentifiable;
    StageResiduals residuals;
};

QString terminationWords(const QString& name)
{
    using Tm = solver::Termination;
    for (const Tm t : {Tm::Convergence, Tm::NoConvergence, Tm::Failure, Tm::UserSuccess, Tm::UserFailure, Tm::Cancelled}) {
        const std::string_view n = solver::terminationName(t);
        if (name == QLatin1StringView(n.data(), qsizetype(n.size())))
            return terminationText(t);
    }
    return name.isEmpty() ? ReportText::tr("not solved") : name;
}

StageText stageText(const QJsonObject& o, int stage, const std::vector<int>& fittedRows, int sessionRows)
{
    StageText s;
    s.present = !o.isEmpty();
    s.parameters = o.value(u"parameters"_s).toInt();
    s.measurements = o.value(u"measurements"_s).toInt();
    s.rank = o.value(u"rank"_s).toInt();
    s.iterations = o.value(u"iterations"_s).toInt();
    s.residualRmsUm = o.value(u"residual_rms_um"_s).toDouble();
    s.termination = terminationWords(o.value(u"termination"_s).toString());
    for (const QJsonValue& c : o.value(u"unidentifiable"_s).toArray()) {
        std::vector<solver::WeightedName> combination;
        for (const QJsonValue& w : c.toArray())
            combination.push_back({w.toObject().value(u"name"_s).toString().toStdString(), w.toObject().value(u"weight"_s).toDouble()});
        s.unidentifiable.push_back(std::move(combination));
    }
    s.residuals.stage = stage;
    for (const QJsonValue& r : o.value(u"residuals_um"_s).toArray())
        s.residuals.residualsUm.push_back(r.toDouble());
    for (const QJsonValue& r : o.value(u"outliers"_s).toArray())
        s.residuals.outliers.push_back(r.toInt());
    s.residuals.fittedRows = fittedRows;
    s.residuals.sessionRows = sessionRows;
    return s;
}

/// What the pages are drawn from: read once, drawn twice (the first pass counts the pages).
struct Content {
    const core::CalibrationReportData* data = nullptr;
    StageText stage1, stage2;
    QList<int> excludedRows;
    QList<CircularReportEntry> tests; ///< before first, then the after tests
    QStringList testErrors;
};

Content prepare(const core::CalibrationReportData& data)
{
    Content c;
    c.data = &data;
    const QJsonObject report = QJsonDocument::fromJson(data.calibration.reportJson).object();
    for (const QJsonValue& r : report.value(u"excluded_rows"_s).toArray())
        c.excludedRows << r.toInt();
    const int rows = int(data.session.rows.size());
    // Residuals are per fitted pose; the plots count the session's rows.
    std::vector<int> fitted;
    for (int row = 1; row <= rows; ++row)
        if (!c.excludedRows.contains(row))
            fitted.push_back(row);
    c.stage1 = stageText(report.value(u"stage1"_s).toObject(), 1, fitted, rows);
    c.stage2 = stageText(report.value(u"stage2"_s).toObject(), 2, fitted, rows);
    QList<storage::CircularTestRecord> records;
    if (data.before)
        records << *data.before;
    records << data.after;
    for (const auto& record : records) {
        auto entry = makeReportEntry(record);
        if (entry)
            c.tests << *entry;
        else
            c.testErrors << entry.error();
    }
    return c;
}

QString notRecorded() { return ReportText::tr("not recorded"); }

QString sourceText(const storage::SessionSource& s)
{
    if (s.kind == storage::SessionSource::Kind::Simulated)
        return ReportText::tr("simulated on the virtual prototype (seed %1)").arg(s.seed);
    if (s.kind == storage::SessionSource::Kind::Machine)
        return ReportText::tr("measured on the machine, assembled from %1").arg(s.fileName);
    return s.fileName.isEmpty() ? ReportText::tr("imported") : ReportText::tr("imported from %1").arg(s.fileName);
}

QString planText(const storage::PlanningSettings& p)
{
    if (p.plan == u"imported"_s)
        return ReportText::tr("imported with the session (not planned here)");
    const QString kind = p.plan == u"optimal"_s ? ReportText::tr("optimal plan")
                         : p.plan == u"paper"_s ? ReportText::tr("the paper's plan")
                         : p.plan == u"task"_s  ? ReportText::tr("task plan")
                                                : p.plan;
    if (p.barsMm.size() > 1) {
        QStringList bars;
        for (const double b : p.barsMm)
            bars << QLocale().toString(b, 'g', 6);
        return ReportText::tr("%1: %2 poses on %3 bars (%4 mm), tool tilt up to %5°")
            .arg(kind)
            .arg(p.points)
            .arg(p.barsMm.size())
            .arg(bars.join(u", "_s), number(p.tiltLimitDeg, 1));
    }
    return ReportText::tr("%1: %2 poses, bar %3 mm, tool tilt up to %4°")
        .arg(kind)
        .arg(p.points)
        .arg(number(p.radiusMm, 1), number(p.tiltLimitDeg, 1));
}

QString note(const storage::SessionRecord& s, const QString& key)
{
    for (const auto& [k, v] : s.notes)
        if (k == key)
            return v;
    return {};
}

void machineSection(ReportLayout& out, const Content& c)
{
    const auto& d = *c.data;
    const auto& s = d.session;
    out.heading(ReportText::tr("Machine, operator and conditions"));
    QStringList lengths;
    for (const double l : d.profile.ballbar.nominalLengthsMm)
        lengths << number(l, 0);
    out.facts({
        {ReportText::tr("Machine (profile)"), d.profile.name},
        {ReportText::tr("Operator"), s.operatorName.isEmpty() ? notRecorded() : s.operatorName},
        {ReportText::tr("Measured"), formatWhen(s.created)},
        {ReportText::tr("Calibrated"), ReportText::tr("%1, HybridCal %2").arg(formatWhen(d.calibration.created), d.calibration.softwareVersion)},
        {ReportText::tr("Air temperature"), s.temperatureC ? ReportText::tr("%1 °C").arg(number(*s.temperatureC, 1)) : notRecorded()},
        {ReportText::tr("Instrument"), ReportText::tr("%1, accuracy ±%2 µm (bars %3 mm)")
                                  .arg(d.profile.ballbar.model, number(d.profile.ballbar.accuracyUm, 2), lengths.join(u", "_s))},
        {ReportText::tr("Calibrated bar length"), s.barLengthMm > 0 ? formatMillimetres(s.barLengthMm, 3) : notRecorded()},
        {ReportText::tr("Session"), ReportText::tr("session %1, %2").arg(s.id).arg(sourceText(s.source))},
    });
}

void setupSection(ReportLayout& out, const Content& c)
{
    const auto& s = c.data->session;
    out.heading(ReportText::tr("Set-up"));
    int excluded = 0;
    for (const auto& r : s.rows)
        excluded += r.excluded ? 1 : 0;
    const int excludedCount = std::max(excluded, int(c.excludedRows.size()));
    const QString predicted = note(s, u"predicted_G_after_p95_um"_s);
    out.facts({
        {ReportText::tr("Ball-bar centre"), ReportText::tr("(%1, %2, %3) mm").arg(number(s.centre.x(), 3), number(s.centre.y(), 3), number(s.centre.z(), 3))},
        {ReportText::tr("Plan"), planText(s.planning)},
        {ReportText::tr("Poses"), excludedCount > 0 ? ReportText::tr("%1 measured, %2 left out of the fit").arg(s.rows.size()).arg(excludedCount)
                                           : ReportText::tr("%1 measured, all fitted").arg(s.rows.size())},
        {ReportText::tr("Predicted accuracy"), predicted.isEmpty() ? notRecorded() : ReportText::tr("G after calibration ≤ %1 µm (95 %)").arg(predicted)},
    });
}

void summarySection(ReportLayout& out, const Content& c)
{
    out.heading(ReportText::tr("Identification"));
    // The one summary sentence of the calibration (printed once).
    out.paragraph(CalibrationsPage::summary(c.data->calibration));
    ReportTable t;
    t.headers = {ReportText::tr("Stage"), ReportText::tr("Parameters"), ReportText::tr("Measurements"), ReportText::tr("Iterations"), ReportText::tr("Solver")};
    t.widths = {0.34, 0.14, 0.16, 0.13, 0.23};
    t.rightAligned = {false, true, true, true, false};
    auto row = [&](const StageText& st, const QString& name) {
        if (st.present)
            t.rows.append({name, QString::number(st.parameters), QString::number(st.measurements), QString::number(st.iterations), st.termination});
    };
    row(c.stage1, ReportText::tr("1: serial chain and centre"));
    row(c.stage2, ReportText::tr("2: parallel legs"));
    out.table(t);
    if (!c.excludedRows.isEmpty()) {
        QStringList rows;
        for (const int r : c.excludedRows)
            rows << QString::number(r);
        out.paragraph(ReportText::tr("Left out of the fit: session rows %1.").arg(rows.join(u", "_s)));
    }
}

void parameterSection(ReportLayout& out, const Content& c)
{
    const auto& cal = c.data->calibration;
    out.heading(ReportText::tr("Identified parameters (±1σ)"), 40);
    ReportTable t;
    t.headers = {ReportText::tr("Parameter"), ReportText::tr("Estimate"), ReportText::tr("1σ"), ReportText::tr("Determined"), ReportText::tr("Meaning")};
    t.widths = {0.115, 0.145, 0.135, 0.245, 0.36};
    t.rightAligned = {false, true, true, false, false};
    QStringList poor;
    const auto catalogue = model::parameterCatalogue();
    for (int i = 0; i < int(catalogue.size()); ++i) {
        const auto& info = catalogue[i];
        const QString unit = fromUtf8View(model::unitSymbol(info.unit));
        const QString name = fromUtf8View(info.name);
        const double estimate = cal.estimate.at(i), sigma = cal.sigma.at(i);
        const QString flag = determinationText(determination(estimate, sigma, info.unit), info.unit);
        if (!flag.isEmpty())
            poor << name;
        t.rows.append({name, u"%1 %2"_s.arg(number(estimate, 2), unit), u"± %1 %2"_s.arg(number(sigma, 2), unit),
                       flag.isEmpty() ? ReportText::tr("well") : flag, parameterMeaning(info)});
        t.marked.append(!flag.isEmpty());
    }
    if (poor.isEmpty())
        out.paragraph(ReportText::tr("Every estimate is well determined (|estimate| ≥ 2σ and 1σ within the limits of %1 µm and %2 arcsec).")
                          .arg(number(poorSigmaLimit(model::ParameterUnit::Micrometre), 0), number(poorSigmaLimit(model::ParameterUnit::Arcsec), 0)));
    else
        out.paragraph(ReportText::tr("Poorly determined (|estimate| < 2σ, or 1σ above %1 µm or %2 arcsec), marked in red: %3.")
                          .arg(number(poorSigmaLimit(model::ParameterUnit::Micrometre), 0),
                               number(poorSigmaLimit(model::ParameterUnit::Arcsec), 0), poor.join(u", "_s)),
                      kWarning);
    out.table(t);
}

void combinationSection(ReportLayout& out, const Content& c)
{
    out.heading(ReportText::tr("What the data cannot determine"));
    bool any = false;
    for (const StageText* st : {&c.stage1, &c.stage2}) {
        if (!st->present || st->unidentifiable.empty())
            continue;
        any = true;
        const int n = int(st->unidentifiable.size());
        const QString stage = st == &c.stage1 ? ReportText::tr("Stage 1") : ReportText::tr("Stage 2");
        out.paragraph(n == 1 ? ReportText::tr("%1: one combination of parameters cannot be identified (rank %2 of %3):").arg(stage).arg(st->rank).arg(st->parameters)
                             : ReportText::tr("%1: %n combinations of parameters cannot be identified (rank %2 of %3):", nullptr, n)
                                   .arg(stage)
                                   .arg(st->rank)
                                   .arg(st->parameters),
                      Qt::black, true);
        for (int i = 0; i < n; ++i)
            out.paragraph(u"%1. %2"_s.arg(i + 1).arg(explainCombination(st->unidentifiable[std::size_t(i)])));
    }
    if (!any)
        out.paragraph(ReportText::tr("Every parameter combination is identified by this session."));
}

void residualSection(ReportLayout& out, const Content& c)
{
    out.heading(ReportText::tr("Residuals"), 70);
    for (const StageText* st : {&c.stage1, &c.stage2}) {
        if (!st->present)
            continue;
        out.keep(st->residuals.residualsUm.empty() ? 12 : 74); // the caption stays with its plot
        out.paragraph(st == &c.stage1 ? ReportText::tr("Stage 1: measured minus modelled ball-bar length, %1 µm RMS.").arg(number(st->residualRmsUm, 3))
                                      : ReportText::tr("Stage 2: measured minus modelled actuator readings d1, d2, d3, %1 µm RMS.").arg(number(st->residualRmsUm, 3)));
        if (st->residuals.residualsUm.empty()) {
            out.paragraph(ReportText::tr("The stored record holds no residuals of this stage."));
            continue;
        }
        const StageResiduals& r = st->residuals;
        out.drawing(62, [&r](QCPPainter& p, const QRectF& rect) { drawResidualPlot(p, rect, r); });
    }
}

QString verdictWord(solver::VerdictState s)
{
    switch (s) {
    case solver::VerdictState::None:
        return ReportText::tr("no limit");
    case solver::VerdictState::Pass:
        return ReportText::tr("pass");
    case solver::VerdictState::Fail:
        return ReportText::tr("FAIL");
    case solver::VerdictState::Unknown:
        return ReportText::tr("unknown");
    }
    return {};
}

QString figureWords(const std::string& figure)
{
    const QString f = QString::fromStdString(figure);
    for (const auto& [prefix, text] : {std::pair{u"backlash of "_s, ReportText::tr("backlash of %1")}, std::pair{u"lag of "_s, ReportText::tr("lag of %1")},
                                       std::pair{u"cyclic error of "_s, ReportText::tr("cyclic error of %1")}})
        if (f.startsWith(prefix))
            return text.arg(f.mid(prefix.size()));
    if (f == u"cyclic error"_s)
        return ReportText::tr("cyclic error");
    return f;
}

/// The unit of a judged figure: lag in ms, an angular axis's backlash in arcsec, else µm.
QString figureUnit(const std::string& figure)
{
    const QString f = QString::fromStdString(figure);
    if (f.startsWith(u"lag of "_s))
        return u"ms"_s;
    if (f.startsWith(u"backlash of θ"_s))
        return ReportText::tr("arcsec");
    return u"µm"_s;
}

void circularSection(ReportLayout& out, const Content& c)
{
    out.heading(ReportText::tr("Circular tests (ISO 230-4)"), 120);
    if (c.tests.isEmpty()) {
        out.paragraph(ReportText::tr("No circular test belongs to this calibration: neither a test of the machine before it nor one that verifies it "
                            "is stored."));
        for (const QString& e : c.testErrors)
            out.paragraph(e, kWarning);
        return;
    }
    if (!c.data->before)
        out.paragraph(ReportText::tr("No test of the machine before this calibration is stored."));
    if (c.data->after.isEmpty())
        out.paragraph(ReportText::tr("No test verifies this calibration yet."));
    for (const QString& e : c.testErrors)
        out.paragraph(e, kWarning);
    QStringList labels;
    for (const auto& e : c.tests)
        labels << e.record.label;
    const QString title = ReportText::tr("Circular test: %1").arg(labels.join(ReportText::tr(" vs ")));
    const QList<CircularReportEntry>& tests = c.tests;
    out.drawing(112, [&](QCPPainter& p, const QRectF& rect) { drawPolarPlot(p, rect, tests, title); });

    const int columns = int(c.tests.size());
    QList<double> widths{0.34};
    for (int i = 0; i < columns; ++i)
        widths << 0.66 / columns;
    QList<bool> right{false};
    for (int i = 0; i < columns; ++i)
        right << true;

    CircularFiguresModel figures;
    figures.setEntries(c.tests);
    ReportTable f;
    f.headers = {ReportText::tr("Figure / condition")};
    for (int col = 0; col < columns; ++col)
        f.headers << figures.headerData(col, Qt::Horizontal).toString();
    f.widths = widths;
    f.rightAligned = right;
    for (int r = 0; r < figures.rowCount(); ++r) {
        QStringList row{CircularFiguresModel::rowName(r)};
        for (int col = 0; col < columns; ++col)
            row << figures.cellText(r, col);
        f.rows.append(row);
    }
    out.table(f);

    out.heading(ReportText::tr("Diagnostics (1σ)"), 50);
    DiagnosticsModel diagnostics;
    diagnostics.setEntries(c.tests);
    ReportTable d;
    d.headers = {ReportText::tr("Figure")};
    for (int col = 0; col < columns; ++col)
        d.headers << diagnostics.headerData(col, Qt::Horizontal).toString();
    d.widths = widths;
    d.rightAligned = right;
    for (int r = 0; r < diagnostics.rowCount(); ++r) {
        QStringList row{diagnostics.rowName(r)};
        for (int col = 0; col < columns; ++col)
            row << diagnostics.cellText(r, col);
        d.rows.append(row);
    }
    out.table(d);
    // Why a figure reads "—" (the viewer's tooltips): one line per reason.
    for (const QString& note : diagnostics.missingNotes())
        out.paragraph(ReportText::tr("— %1").arg(note), QColor(90, 90, 90));

    out.heading(ReportText::tr("Tolerance verdicts"));
    const auto& limits = c.data->profile.tolerances;
    if (limits.empty()) {
        out.paragraph(ReportText::tr("No acceptance limits set for this machine profile: no verdict."));
        return;
    }
    ReportTable v;
    v.headers = {ReportText::tr("Test"), ReportText::tr("Figure"), ReportText::tr("Value"), ReportText::tr("Limit"), ReportText::tr("Margin"), ReportText::tr("Verdict")};
    v.widths = {0.18, 0.26, 0.14, 0.14, 0.14, 0.14};
    v.rightAligned = {false, false, true, true, true, false};
    for (const auto& e : c.tests) {
        const solver::TestVerdict verdict = solver::judge(limits, e.analysis, e.diagnostics ? &*e.diagnostics : nullptr);
        for (const auto& fv : verdict.figures) {
            const QString unit = figureUnit(fv.figure);
            auto withUnit = [&unit](double v) { return u"%1 %2"_s.arg(number(v, 2), unit); };
            v.rows.append({e.record.label, figureWords(fv.figure), fv.value ? withUnit(*fv.value) : ReportText::tr("—"), withUnit(fv.limit),
                           fv.margin ? withUnit(*fv.margin) : ReportText::tr("—"),
                           fv.reason.empty() ? verdictWord(fv.state) : u"%1 (%2)"_s.arg(verdictWord(fv.state), QString::fromStdString(fv.reason))});
            v.marked.append(fv.state == solver::VerdictState::Fail);
        }
        // The closest call: the margin of the figure nearest its limit (relative), in its unit.
        const QString closest = verdict.smallestMargin ? u"%1 %2 (%3)"_s.arg(number(*verdict.smallestMargin, 2), figureUnit(verdict.closestFigure),
                                                                             figureWords(verdict.closestFigure))
                                                       : QString();
        v.rows.append({e.record.label, ReportText::tr("overall"), QString(), QString(), closest,
                       verdictWord(verdict.overall)});
        v.marked.append(verdict.overall == solver::VerdictState::Fail);
    }
    out.table(v);
}

void compensationSection(ReportLayout& out, const Content& c)
{
    out.heading(ReportText::tr("Compensation"));
    // The calibration's state (storage/CalibrationLifecycle): an export is recorded as the state
    // "compensation exported"; a later verification replaces it, so it is then not known.
    const storage::CalibrationRecord& cal = c.data->calibration;
    using S = storage::CalibrationState;
    QString state = CalibrationsPage::stateText(cal.state);
    if (cal.state == S::Rejected && !cal.stateReason.isEmpty())
        state = ReportText::tr("%1: %2").arg(state, cal.stateReason);
    if (cal.stateChanged.isValid())
        state = ReportText::tr("%1 (since %2)").arg(state, formatWhen(cal.stateChanged));
    QString exported;
    switch (cal.state) {
    case S::CompensationExported: exported = ReportText::tr("yes"); break;
    case S::Verified: exported = ReportText::tr("not recorded (the calibration has been verified since)"); break;
    case S::Rejected: exported = ReportText::tr("no (rejected)"); break;
    case S::Measured:
    case S::Identified: exported = ReportText::tr("no"); break;
    }
    out.facts({{ReportText::tr("State"), state},
               {ReportText::tr("Compensation exported"), exported},
               {ReportText::tr("Verified by"), c.data->after.isEmpty() ? ReportText::tr("no circular test yet")
                                                               : ReportText::tr("circular tests after compensation: %1").arg(c.data->after.size())}});
}

void signOffSection(ReportLayout& out)
{
    out.heading(ReportText::tr("Sign-off"), 50);
    const QString line = u"______________________________"_s;
    out.facts({{ReportText::tr("Prepared by"), line}, {ReportText::tr("Date"), line}, {ReportText::tr("Signature"), line}});
    out.space(4);
    out.facts({{ReportText::tr("Checked by"), line}, {ReportText::tr("Date"), line}, {ReportText::tr("Signature"), line}});
}

int drawReport(QPdfWriter& writer, const Content& c, int totalPages)
{
    QCPPainter painter;
    if (!painter.begin(&writer))
        return 0;
    const auto& d = *c.data;
    ReportLayout out(writer, painter, ReportText::tr("HybridCal %1 · calibration %2 · %3").arg(QStringLiteral(HYBRIDCAL_VERSION)).arg(d.calibration.id).arg(d.profile.name),
                     totalPages);
    out.title(ReportText::tr("Calibration report"), ReportText::tr("Calibration %1 of “%2”, generated %3")
                                                .arg(d.calibration.id)
                                                .arg(d.profile.name, QLocale().toString(QDateTime::currentDateTime(), QLocale::ShortFormat)));
    machineSection(out, c);
    setupSection(out, c);
    summarySection(out, c);
    parameterSection(out, c);
    combinationSection(out, c);
    residualSection(out, c);
    circularSection(out, c);
    compensationSection(out, c);
    signOffSection(out);
    const int pages = out.finish();
    return painter.end() ? pages : 0;
}

void setUp(QPdfWriter& writer, const core::CalibrationReportData& data)
{
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    // 96 dpi as the circular-test report: QCustomPlot lays out its fonts for the screen.
    writer.setResolution(96);
    writer.setTitle(ReportText::tr("Calibration report %1").arg(data.calibration.id));
    writer.setCreator(u"HybridCal "_s + QStringLiteral(HYBRIDCAL_VERSION));
}

} // namespace

std::expected<int, QString> writeCalibrationReportPdf(const QString& path, const core::CalibrationReportData& data)
{
    const QString shown = QDir::toNativeSeparators(path);
    if (const auto target = storage::checkOutputTarget(path); !target)
        return std::unexpected(ReportText::tr("cannot write the PDF report '%1': %2").arg(shown, target.error().message));
    const Content content = prepare(data);
    // First pass: count the pages, so that each can say "page k of n".
    int pages = 0;
    {
        QBuffer counting;
        counting.open(QIODevice::WriteOnly);
        QPdfWriter writer(&counting);
        setUp(writer, data);
        pages = drawReport(writer, content, 0);
    }
    if (pages <= 0)
        return std::unexpected(ReportText::tr("cannot make the PDF report '%1'").arg(shown));
    QBuffer file;
    if (!file.open(QIODevice::WriteOnly))
        return std::unexpected(ReportText::tr("cannot make the PDF report: %1").arg(file.errorString()));
    {
        QPdfWriter writer(&file);
        setUp(writer, data);
        const int drawn = drawReport(writer, content, pages);
        if (drawn != pages)
            return std::unexpected(ReportText::tr("the PDF report '%1' could not be completed").arg(shown));
    }
    if (file.data().isEmpty())
        return std::unexpected(ReportText::tr("the PDF report '%1' could not be made (it came out empty)").arg(shown));
    if (const auto written = storage::writeFileAtomically(path, file.data()); !written)
        return std::unexpected(ReportText::tr("cannot write the PDF report '%1': %2").arg(shown, written.error().message));
    return pages;
}

} // namespace hc::ui
