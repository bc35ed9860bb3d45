#include "ui/CalibrationWizard.h"

#include "core/CalibrationJob.h"
#include "core/ReportJson.h"
#include "model/ErrorParameters.h"
#include "solver/CircularAnalysis.h"
#include "solver/Prototype.h"
#include "storage/CalibrationRepository.h"
#include "storage/CircularTestRepository.h"
#include "storage/Database.h"
#include "storage/Importers.h"
#include "storage/ParameterFile.h"
#include "storage/SessionRepository.h"
#include "ui/CircularReportPdf.h"
#include "ui/CircularReportViewer.h"
#include "ui/PolarDeviationPlot.h"
#include "ui/RecordTableModel.h"

#include <qcustomplot.h>

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QtConcurrent>

#include <cmath>
#include <random>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

QString trw(const char* text) { return QCoreApplication::translate("hc::ui::CalibrationWizard", text); }
QString qs(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }
QString num(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

QDoubleSpinBox* spin(QWidget* parent, double min, double max, double value, int decimals, const QString& suffix, const QString& name)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setValue(value);
    box->setSuffix(suffix);
    box->setObjectName(name);
    return box;
}


/// Detach a job from its page and let it delete itself when its worker returns: nothing of the
/// page is called any more, and no destructor waits for the worker on the UI thread.
template <class Job>
void retireJob(Job* job, QObject* owner)
{
    QObject::disconnect(job, nullptr, owner, nullptr);
    job->setParent(nullptr);
    QObject::connect(job, &Job::finished, job, &QObject::deleteLater);
    QObject::connect(job, &Job::failed, job, &QObject::deleteLater);
    if constexpr (requires { &Job::cancelled; }) {
        QObject::connect(job, &Job::cancelled, job, &QObject::deleteLater);
        job->requestCancel();
    }
}

/// The bar length the session was measured with: the file's own when it gives one.
double sessionBarLength(const CalibrationState& s)
{
    return s.session && s.session->nominalLength > 0 ? s.session->nominalLength : s.barLengthMm;
}

/// A default output name that does not overwrite the previous calibration's files.
QString defaultOutputName(const QString& profile, const QString& suffix)
{
    QStringList words;
    QString word;
    for (const QChar c : profile + u' ') {
        if (c.isLetterOrNumber() || c == u'_')
            word += c;
        else if (!word.isEmpty())
            words << std::exchange(word, QString());
    }
    QString name = words.join(u'-');
    if (name.isEmpty())
        name = u"machine"_s;
    return u"hybridcal-%1-%2.%3"_s.arg(name, QDateTime::currentDateTime().toString(u"yyyyMMdd-HHmmss"_s), suffix);
}

const model::ParameterInfo* infoOf(const std::string& name)
{
    const auto index = model::parameterIndex(name);
    return index ? &model::parameterCatalogue()[*index] : nullptr;
}

} // namespace

QString explainCombination(const std::vector<solver::WeightedName>& combination)
{
    if (combination.empty())
        return {};
    QStringList terms, meanings;
    for (std::size_t i = 0; i < combination.size() && i < 4; ++i) {
        const auto& w = combination[i];
        const QString magnitude = num(std::abs(w.weight), 2);
        const QString name = QString::fromStdString(w.name);
        if (i == 0)
            terms << (w.weight < 0 ? u"−%1 %2"_s : u"%1 %2"_s).arg(magnitude, name);
        else
            terms << (w.weight < 0 ? u"− %1 %2"_s : u"+ %1 %2"_s).arg(magnitude, name);
        if (const auto* info = infoOf(w.name))
            meanings << u"%1 (%2)"_s.arg(qs(info->meaning), QString::fromStdString(w.name));
        else
            meanings << QString::fromStdString(w.name);
    }
    const QString list = meanings.size() > 1 ? trw("%1 and %2").arg(meanings.mid(0, meanings.size() - 1).join(u", "_s), meanings.last())
                                             : meanings.first();
    return trw("The ball-bar readings cannot tell %1 apart: moving them together as %2 changes no measured length. "
               "This combination is left at zero (minimum-norm solution); measure with another centre to determine it.")
        .arg(list, terms.join(u' '));
}

/// A page of the guided calibration, with access to the wizard's shared state.
class PageBase : public QWizardPage {
public:
    using QWizardPage::QWizardPage;
    CalibrationWizard* cw() const { return qobject_cast<CalibrationWizard*>(wizard()); }
};

// ---------------------------------------------------------------------------------------------
// 1. Machine and set-up

class SetupPageW final : public PageBase {
public:
    explicit SetupPageW(QWidget* parent = nullptr) : PageBase(parent)
    {
        setTitle(tr("Machine and set-up"));
        setSubTitle(tr("Choose the machine profile and describe how the ball-bar is mounted."));
        auto* form = new QFormLayout(this);
        form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
        m_profile = new QComboBox(this);
        m_profile->setObjectName(u"profile"_s);
        m_profile->setMinimumWidth(360);
        form->addRow(tr("Machine &profile:"), m_profile);
        auto* centre = new QHBoxLayout;
        m_cx = spin(this, -5000, 5000, 0, 3, tr(" mm"), u"centreX"_s);
        m_cy = spin(this, -5000, 5000, 0, 3, tr(" mm"), u"centreY"_s);
        m_cz = spin(this, -5000, 5000, 1500, 3, tr(" mm"), u"centreZ"_s);
        centre->addWidget(new QLabel(tr("x"), this));
        centre->addWidget(m_cx);
        centre->addWidget(new QLabel(tr("y"), this));
        centre->addWidget(m_cy);
        centre->addWidget(new QLabel(tr("z"), this));
        centre->addWidget(m_cz);
        centre->addStretch(1);
        form->addRow(tr("Ball-bar centre (nominal):"), centre);
        m_bar = spin(this, 1, 2000, 150, 3, tr(" mm"), u"barLength"_s);
        form->addRow(tr("&Bar length:"), m_bar);
        m_accuracy = spin(this, 0.01, 100, 0.5, 2, tr(" µm"), u"accuracy"_s);
        form->addRow(tr("Bar &accuracy (±):"), m_accuracy);
        m_temperature = spin(this, -20, 60, 20, 1, tr(" °C"), u"temperature"_s);
        m_temperatureKnown = new QCheckBox(tr("recorded"), this);
        m_temperatureKnown->setChecked(true);
        auto* t = new QHBoxLayout;
        t->addWidget(m_temperature);
        t->addWidget(m_temperatureKnown);
        t->addStretch(1);
        form->addRow(tr("Air temperature:"), t);
        m_operator = new QLineEdit(this);
        m_operator->setObjectName(u"operator"_s);
        m_operator->setMinimumWidth(360);
        form->addRow(tr("&Operator:"), m_operator);
        auto* hint = new QLabel(tr("The paper's set-up: centre (0, 0, 1500) mm, a 150 mm bar (Renishaw QC10, ±0.5 µm)."), this);
        hint->setWordWrap(true);
        hint->setEnabled(false);
        form->addRow(hint);
        connect(m_profile, &QComboBox::currentIndexChanged, this, [this]() { emit completeChanged(); });
    }

    void initializePage() override
    {
        auto* w = cw();
        const QSignalBlocker block(m_profile);
        const qint64 current = m_profile->currentData().toLongLong();
        m_profile->clear();
        for (const auto& p : w->profiles())
            m_profile->addItem(p.name, p.id);
        const int index = m_profile->findData(current ? current : w->state().profile.id);
        m_profile->setCurrentIndex(index >= 0 ? index : 0);
    }

    bool isComplete() const override { return m_profile->currentIndex() >= 0; }

    bool validatePage() override
    {
        auto& s = cw()->state();
        const auto& profiles = cw()->profiles();
        const storage::MachineProfile profile = profiles.value(m_profile->currentIndex());
        const Eigen::Vector3d centre(m_cx->value(), m_cy->value(), m_cz->value());
        // Compared with what this page set last (an imported session may have moved s.centre):
        // a new machine, centre or bar invalidates the plan and everything computed from it.
        const Committed now{profile.id, centre, m_bar->value()};
        if (!m_committed || m_committed->profileId != now.profileId || m_committed->centre != now.centre
            || m_committed->barLengthMm != now.barLengthMm || s.profile.id != profile.id) {
            s.clearPlan();
            s.profile = profile;
            s.centre = centre;
            s.barLengthMm = now.barLengthMm;
        }
        m_committed = now;
        s.accuracyUm = m_accuracy->value();
        s.temperatureC = m_temperatureKnown->isChecked() ? std::optional<double>(m_temperature->value()) : std::nullopt;
        s.operatorName = m_operator->text().trimmed();
        return true;
    }

    struct Committed {
        qint64 profileId = 0;
        Eigen::Vector3d centre;
        double barLengthMm = 0;
    };
    std::optional<Committed> m_committed;
    QComboBox* m_profile;
    QDoubleSpinBox *m_cx, *m_cy, *m_cz, *m_bar, *m_accuracy, *m_temperature;
    QCheckBox* m_temperatureKnown;
    QLineEdit* m_operator;
};

// ---------------------------------------------------------------------------------------------
// 2. Plan

class PlanPageW final : public PageBase {
public:
    explicit PlanPageW(QWidget* parent = nullptr) : PageBase(parent), m_preview(new QCustomPlot(this))
    {
        setTitle(tr("Measurement plan"));
        setSubTitle(tr("Where the tool ball goes around the centre ball. More spread gives better observability."));
        auto* controls = new QHBoxLayout;
        m_paper = new QRadioButton(tr("&Paper's hemisphere plan"), this);
        m_optimal = new QRadioButton(tr("&Optimal (D-optimal) plan"), this);
        m_paper->setChecked(true);
        m_paper->setObjectName(u"paperPlan"_s);
        m_optimal->setObjectName(u"optimalPlan"_s);
        controls->addWidget(m_paper);
        controls->addWidget(m_optimal);
        controls->addSpacing(12);
        controls->addWidget(new QLabel(tr("Poses:"), this));
        m_points = new QSpinBox(this);
        m_points->setRange(8, 400);
        m_points->setValue(32);
        m_points->setObjectName(u"points"_s);
        controls->addWidget(m_points);
        controls->addWidget(new QLabel(tr("Tilt limit:"), this));
        m_tilt = spin(this, 0, 90, 30, 1, tr(" °"), u"tiltLimit"_s);
        controls->addWidget(m_tilt);
        m_update = new QPushButton(tr("&Update plan"), this);
        m_update->setObjectName(u"updatePlan"_s);
        controls->addWidget(m_update);
        controls->addStretch(1);

        m_indices = new QLabel(this);
        m_indices->setObjectName(u"indices"_s);
        m_indices->setWordWrap(true);
        m_indices->setTextInteractionFlags(Qt::TextSelectableByMouse);

        m_preview->setMinimumHeight(300);
        m_preview->plotLayout()->clear();
        for (int i = 0; i < 2; ++i) {
            auto* rect = new QCPAxisRect(m_preview);
            m_preview->plotLayout()->addElement(1, i, rect);
            rect->axis(QCPAxis::atBottom)->setLabel(i == 0 ? tr("x (mm)") : tr("x (mm)"));
            rect->axis(QCPAxis::atLeft)->setLabel(i == 0 ? tr("y (mm)") : tr("z (mm)"));
            m_rects[i] = rect;
        }
        m_preview->plotLayout()->addElement(0, 0, new QCPTextElement(m_preview, tr("Top view (XY)"), QFont(font().family(), 10, QFont::Bold)));
        m_preview->plotLayout()->addElement(0, 1, new QCPTextElement(m_preview, tr("Side view (XZ)"), QFont(font().family(), 10, QFont::Bold)));
        m_preview->plotLayout()->setRowStretchFactor(0, 0.001);

        auto* layout = new QVBoxLayout(this);
        layout->addLayout(controls);
        layout->addWidget(m_preview, 1);
        layout->addWidget(m_indices);
        connect(m_update, &QPushButton::clicked, this, [this]() { computePlan(); });
        connect(&m_watcher, &QFutureWatcher<std::expected<solver::MeasurementPlan, solver::SolverError>>::finished, this,
                [this]() { showPlan(m_watcher.result()); });
    }

    void initializePage() override
    {
        if (!cw()->state().plan)
            computePlan();
    }

    bool isComplete() const override { return cw()->state().plan.has_value() && !m_watcher.isRunning(); }

    void computePlan()
    {
        auto& s = cw()->state();
        s.clearPlan();
        s.planOptions.kind = m_optimal->isChecked() ? solver::PlanKind::Optimal : solver::PlanKind::Paper;
        s.planOptions.points = m_points->value();
        s.planOptions.tiltLimitDeg = m_tilt->value();
        s.planOptions.radius = s.barLengthMm;
        s.planOptions.centre = s.centre;
        if (const std::string invalid = s.planOptions.validate(); !invalid.empty()) {
            m_indices->setText(tr("<span style='color:#b00020'>%1</span>").arg(QString::fromStdString(invalid).toHtmlEscaped()));
            emit completeChanged();
            return;
        }
        m_indices->setText(tr("Computing the plan…"));
        m_update->setEnabled(false);
        m_watcher.setFuture(QtConcurrent::run([geometry = s.profile.geometry, options = s.planOptions]() {
            return solver::planMeasurements(geometry, options);
        }));
        emit completeChanged();
    }

    void showPlan(const std::expected<solver::MeasurementPlan, solver::SolverError>& plan)
    {
        m_update->setEnabled(true);
        auto& s = cw()->state();
        for (QCPAxisRect* rect : m_rects)
            for (QCPGraph* g : rect->graphs())
                m_preview->removeGraph(g);
        if (!plan) {
            m_indices->setText(tr("<span style='color:#b00020'>No plan: %1</span>").arg(QString::fromStdString(plan.error().message).toHtmlEscaped()));
            m_preview->replot();
            emit completeChanged();
            return;
        }
        s.plan = *plan;
        QVector<double> x, y, z;
        for (const auto& p : plan->poses) {
            x << p.q.x();
            y << p.q.y();
            z << p.q.z();
        }
        for (int i = 0; i < 2; ++i) {
            QCPAxisRect* rect = m_rects[i];
            auto* poses = m_preview->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            poses->setData(x, i == 0 ? y : z, true);
            poses->setLineStyle(QCPGraph::lsNone);
            poses->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0x1f, 0x77, 0xb4), 7));
            auto* centre = m_preview->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
            centre->setData({s.centre.x()}, {i == 0 ? s.centre.y() : s.centre.z()});
            centre->setLineStyle(QCPGraph::lsNone);
            centre->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QColor(0xd6, 0x27, 0x28), 12));
            // Equal spans on both axes (around the centre ball) so the hemisphere is not distorted.
            const Eigen::Vector2d c(s.centre.x(), i == 0 ? s.centre.y() : s.centre.z());
            double half = 0;
            for (int k = 0; k < x.size(); ++k)
                half = std::max({half, std::abs(x[k] - c.x()), std::abs((i == 0 ? y[k] : z[k]) - c.y())});
            half = half * 1.12 + 1.0;
            rect->axis(QCPAxis::atBottom)->setRange(c.x() - half, c.x() + half);
            rect->axis(QCPAxis::atLeft)->setRange(i == 0 ? c.y() - half : c.y() - 0.15 * half, i == 0 ? c.y() + half : c.y() + 1.85 * half);
        }
        m_preview->replot();
        const auto& o = plan->indices;
        m_indices->setText(tr("%1 poses, all within the strokes and the wrist limit (reachable). Stage-1 rank %2 of %7. "
                              "Observability: O1 = %3, O2 = %4, O3 = %5, O4 = %6 (larger is better).")
                               .arg(plan->poses.size())
                               .arg(o.rank)
                               .arg(QLocale().toString(o.O1, 'g', 4), QLocale().toString(o.O2, 'g', 4), QLocale().toString(o.O3, 'g', 4),
                                    QLocale().toString(o.O4, 'g', 4))
                               .arg(model::kStage1Count));
        emit completeChanged();
    }

    QCustomPlot* m_preview;
    QCPAxisRect* m_rects[2] = {};
    QRadioButton *m_paper, *m_optimal;
    QSpinBox* m_points;
    QDoubleSpinBox* m_tilt;
    QPushButton* m_update;
    QLabel* m_indices;
    QFutureWatcher<std::expected<solver::MeasurementPlan, solver::SolverError>> m_watcher;
};

// ---------------------------------------------------------------------------------------------
// 3. Acquire

struct MeasurementView {
    int index = 0;
    model::Measurement m;
};

class AcquirePageW final : public PageBase {
public:
    explicit AcquirePageW(QWidget* parent = nullptr) : PageBase(parent)
    {
        setTitle(tr("Acquire measurements"));
        setSubTitle(tr("Import the session recorded on the machine, or simulate one on a virtual prototype."));
        using MV = MeasurementView;
        auto deg = [](int j) { return [j](const MV& v) { return num(v.m.encodersDeg[j], 4); }; };
        const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
        m_model = new RecordTableModel<MV>(
            {
                {tr("#"), [](const MV& v) { return QString::number(v.index); }, [](const MV& v) { return v.index; }, right},
                {tr("θ1 (°)"), deg(0), {}, right},
                {tr("θ2 (°)"), deg(1), {}, right},
                {tr("t3 (mm)"), deg(2), {}, right},
                {tr("θ4 (°)"), deg(3), {}, right},
                {tr("θ5 (°)"), deg(4), {}, right},
                {tr("d1 (mm)"), [](const MV& v) { return num(v.m.actuators[0], 4); }, {}, right},
                {tr("d2 (mm)"), [](const MV& v) { return num(v.m.actuators[1], 4); }, {}, right},
                {tr("d3 (mm)"), [](const MV& v) { return num(v.m.actuators[2], 4); }, {}, right},
                {tr("Length (mm)"), [](const MV& v) { return num(v.m.length, 5); }, {}, right},
            },
            this);

        m_import = new QRadioButton(tr("&Import a session file"), this);
        m_simulate = new QRadioButton(tr("&Simulate on a virtual prototype"), this);
        m_simulate->setChecked(true);
        m_path = new QLineEdit(this);
        m_path->setObjectName(u"sessionPath"_s);
        m_path->setPlaceholderText(tr("session.csv"));
        auto* browse = new QPushButton(tr("Browse…"), this);
        m_preset = new QComboBox(this);
        m_preset->setObjectName(u"errorPreset"_s);
        m_preset->addItem(tr("Paper's assumed errors (Table 4)"), u"paper"_s);
        m_preset->addItem(tr("Random errors (±25″, ±25 µm)"), u"random"_s);
        m_preset->addItem(tr("No errors (nominal machine)"), u"none"_s);
        m_seed = new QSpinBox(this);
        m_seed->setRange(1, 1'000'000);
        m_seed->setValue(1);
        m_seed->setObjectName(u"seed"_s);
        m_noise = spin(this, 0, 50, 0.5, 2, tr(" µm"), u"noise"_s);
        m_acquire = new QPushButton(tr("&Acquire"), this);
        m_acquire->setObjectName(u"acquire"_s);
        m_message = new QLabel(this);
        m_message->setWordWrap(true);
        m_message->setObjectName(u"acquireMessage"_s);

        auto* grid = new QGridLayout;
        grid->addWidget(m_import, 0, 0);
        grid->addWidget(m_path, 0, 1, 1, 4);
        grid->addWidget(browse, 0, 5);
        grid->addWidget(m_simulate, 1, 0);
        grid->addWidget(m_preset, 1, 1);
        grid->addWidget(new QLabel(tr("Seed:"), this), 1, 2);
        grid->addWidget(m_seed, 1, 3);
        grid->addWidget(new QLabel(tr("Noise ±:"), this), 1, 4);
        grid->addWidget(m_noise, 1, 5);
        grid->setColumnStretch(1, 1);
        auto* table = new QTableView(this);
        table->setModel(m_model);
        table->verticalHeader()->hide();
        table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
        auto* layout = new QVBoxLayout(this);
        layout->addLayout(grid);
        auto* row = new QHBoxLayout;
        row->addWidget(m_acquire);
        row->addWidget(m_message, 1);
        layout->addLayout(row);
        layout->addWidget(table, 1);

        connect(browse, &QPushButton::clicked, this, [this]() {
            const QString p = QFileDialog::getOpenFileName(this, tr("Import measurement session"), QString(), tr("Session files (*.csv)"));
            if (!p.isEmpty()) {
                m_path->setText(p);
                m_import->setChecked(true);
            }
        });
        connect(m_acquire, &QPushButton::clicked, this, [this]() { acquire(); });
    }

    void initializePage() override
    {
        const auto& s = cw()->state();
        m_noise->setValue(s.accuracyUm);
        if (!s.session) {
            // Discarded by a change on an earlier page: show nothing stale.
            m_model->setRecords({});
            m_message->clear();
        }
    }

    bool isComplete() const override { return cw()->state().session.has_value(); }

    void fail(const QString& text)
    {
        m_message->setText(u"<span style='color:#b00020'>%1</span>"_s.arg(text.toHtmlEscaped()));
    }

    void acquire()
    {
        auto& s = cw()->state();
        s.clearSession();
        m_model->setRecords({});
        if (m_import->isChecked()) {
            auto record = storage::readSessionForImport(m_path->text());
            if (!record) {
                s.rejectedRows = record.error().toString();
                fail(tr("The file was refused, nothing was imported: %1").arg(s.rejectedRows));
                emit completeChanged();
                return;
            }
            s.session = storage::toMeasurementSession(*record);
            s.source = record->source;
            s.centre = s.session->centre;
            s.rejectedRows.clear();
        } else {
            if (!s.plan) {
                fail(tr("Go back and compute a plan first."));
                emit completeChanged();
                return;
            }
            model::Machine truth{s.profile.geometry, {}};
            const QString preset = m_preset->currentData().toString();
            const auto seed = std::uint64_t(m_seed->value());
            if (preset == u"paper")
                truth.errors = solver::paperErrors(seed);
            else if (preset == u"random") {
                std::mt19937_64 rng(seed);
                truth.errors = solver::randomErrors(rng);
            }
            solver::SimulationOptions options;
            options.seed = seed;
            options.noise.ballbarUm = m_noise->value();
            options.noise.actuatorUm = m_noise->value();
            auto session = solver::simulateSession(truth, s.centre, s.plan->poses, options);
            if (!session) {
                fail(tr("Simulation failed: %1").arg(QString::fromStdString(session.error().message)));
                emit completeChanged();
                return;
            }
            session->nominalLength = s.barLengthMm;
            s.session = *session;
            s.source = {};
            s.source.kind = storage::SessionSource::Kind::Simulated;
            s.source.seed = seed;
            s.source.truth = truth.errors;
        }
        QList<MeasurementView> rows;
        for (std::size_t i = 0; i < s.session->measurements.size(); ++i)
            rows.append({int(i) + 1, s.session->measurements[i]});
        m_model->setRecords(rows);
        solver::IdentificationOptions check;
        const std::string problem = solver::validateSession(*s.session, check);
        if (!problem.empty()) {
            fail(tr("%1 poses read, but the session cannot be identified: %2").arg(rows.size()).arg(QString::fromStdString(problem)));
            s.session.reset();
        } else {
            m_message->setText(tr("%1 poses ready (%2).")
                                   .arg(rows.size())
                                   .arg(s.source.kind == storage::SessionSource::Kind::Simulated
                                            ? tr("simulated, seed %1").arg(s.source.seed)
                                            : tr("imported from %1").arg(s.source.fileName)));
        }
        emit completeChanged();
    }

    RecordTableModel<MeasurementView>* m_model;
    QRadioButton *m_import, *m_simulate;
    QLineEdit* m_path;
    QComboBox* m_preset;
    QSpinBox* m_seed;
    QDoubleSpinBox* m_noise;
    QPushButton* m_acquire;
    QLabel* m_message;
};

// ---------------------------------------------------------------------------------------------
// 4. Identify

class IdentifyPageW final : public PageBase {
public:
    explicit IdentifyPageW(QWidget* parent = nullptr) : PageBase(parent)
    {
        setTitle(tr("Identify"));
        setSubTitle(tr("Stage 1 identifies the serial chain and the ball-bar centre, stage 2 the legs. "
                       "The solver runs in the background; you can cancel at any time."));
        m_status = new QLabel(tr("Waiting to start."), this);
        m_status->setObjectName(u"solveStatus"_s);
        m_status->setWordWrap(true);
        m_progress = new QProgressBar(this);
        m_progress->setRange(0, 0);
        m_progress->hide();
        m_cost = new QLabel(this);
        m_cost->setObjectName(u"solveCost"_s);
        m_cancel = new QPushButton(tr("&Cancel solve"), this);
        m_cancel->setObjectName(u"cancelSolve"_s);
        m_cancel->setEnabled(false);
        m_restart = new QPushButton(tr("&Solve again"), this);
        m_restart->setObjectName(u"restartSolve"_s);
        auto* buttons = new QHBoxLayout;
        buttons->addWidget(m_cancel);
        buttons->addWidget(m_restart);
        buttons->addStretch(1);
        m_costPlot = new QCustomPlot(this);
        m_costPlot->setMinimumHeight(260);
        m_costPlot->xAxis->setLabel(tr("Iteration"));
        m_costPlot->yAxis->setLabel(tr("Cost ½Σr² (µm²)"));
        m_costPlot->yAxis->setScaleType(QCPAxis::stLogarithmic);
        m_costPlot->yAxis->setTicker(QSharedPointer<QCPAxisTickerLog>::create());
        m_costPlot->yAxis->setNumberFormat(u"eb"_s);
        m_costPlot->yAxis->setNumberPrecision(0);
        for (int stage = 0; stage < 2; ++stage) {
            QCPGraph* g = m_costPlot->addGraph();
            g->setName(stage == 0 ? tr("Stage 1: serial chain and centre") : tr("Stage 2: legs"));
            g->setPen(QPen(PolarDeviationPlot::paletteColour(stage == 0 ? 1 : 2), 2));
            g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 6));
        }
        m_costPlot->legend->setVisible(true);
        m_costPlot->xAxis->setRange(0, 10);
        m_costPlot->yAxis->setRange(1e-3, 1e6);
        auto* layout = new QVBoxLayout(this);
        layout->addWidget(m_status);
        layout->addWidget(m_progress);
        layout->addWidget(m_cost);
        layout->addLayout(buttons);
        layout->addWidget(m_costPlot, 1);
        connect(m_cancel, &QPushButton::clicked, this, [this]() {
            if (m_job) {
                m_job->requestCancel();
                m_status->setText(tr("Cancelling…"));
            }
        });
        connect(m_restart, &QPushButton::clicked, this, [this]() { start(); });
    }

    void initializePage() override
    {
        if (!cw()->state().summary)
            start();
    }

    void cleanupPage() override
    {
        if (m_job)
            m_job->requestCancel();
    }

    bool isComplete() const override
    {
        const auto& s = cw()->state();
        return s.summary.has_value() && !m_job;
    }

    void start()
    {
        auto& s = cw()->state();
        if (!s.session)
            return;
        if (m_job) {
            // Still cancelling (the user went Back and came again): let it finish on its own.
            retireJob(m_job.data(), this);
            m_job = nullptr;
        }
        s.clearResults();
        core::CalibrationJobParams params{s.profile.geometry, *s.session, s.identification};
        m_job = new core::CalibrationJob(std::move(params), this);
        connect(m_job, &core::CalibrationJob::progress, this, [this](int stage, int iteration, double cost) {
            m_cost->setText(tr("Stage %1 · iteration %2 · cost %3 µm²").arg(stage).arg(iteration).arg(QLocale().toString(cost, 'g', 6)));
            if (stage >= 1 && stage <= 2 && cost > 0) {
                m_costPlot->graph(stage - 1)->addData(iteration, cost);
                m_costPlot->rescaleAxes();
                m_costPlot->xAxis->setRange(-0.5, std::max(10.0, m_costPlot->xAxis->range().upper + 0.5));
                const QCPRange y = m_costPlot->yAxis->range();
                m_costPlot->yAxis->setRange(y.lower / 3, y.upper * 3);
                m_costPlot->replot(QCustomPlot::rpQueuedReplot);
            }
        });
        connect(m_job, &core::CalibrationJob::finished, this, [this](const solver::CalibrationSummary& summary) {
            cw()->state().summary = summary;
            done(summary.ok() ? tr("Done: %1").arg(QString::fromStdString(summary.message))
                            : tr("Finished with problems: %1").arg(QString::fromStdString(summary.message)));
        });
        connect(m_job, &core::CalibrationJob::cancelled, this, [this]() { done(tr("Cancelled. Press “Solve again” to restart.")); });
        connect(m_job, &core::CalibrationJob::failed, this, [this](const QString& message) { done(tr("The solve failed: %1").arg(message)); });
        m_status->setText(tr("Solving %1 measurements…").arg(s.session->measurements.size()));
        for (int g = 0; g < m_costPlot->graphCount(); ++g)
            m_costPlot->graph(g)->data()->clear();
        m_costPlot->replot();
        m_cost->clear();
        m_progress->show();
        m_cancel->setEnabled(true);
        m_restart->setEnabled(false);
        m_job->start();
        emit completeChanged();
    }

    void done(const QString& text)
    {
        m_status->setText(text);
        m_progress->hide();
        m_cancel->setEnabled(false);
        m_restart->setEnabled(true);
        if (m_job) {
            m_job->deleteLater();
            m_job = nullptr;
        }
        emit completeChanged();
    }

    core::CalibrationJob* job() const { return m_job; }

    QPointer<core::CalibrationJob> m_job;
    QCustomPlot* m_costPlot;
    QLabel *m_status, *m_cost;
    QProgressBar* m_progress;
    QPushButton *m_cancel, *m_restart;
};

// ---------------------------------------------------------------------------------------------
// 5. Review

struct ParameterRow {
    int stage = 1;
    QString name, unit, meaning;
    double estimate = 0, sigma = 0;
};

class ReviewPageW final : public PageBase {
public:
    explicit ReviewPageW(QWidget* parent = nullptr) : PageBase(parent), m_residuals(new QCustomPlot(this))
    {
        setTitle(tr("Review the result"));
        setSubTitle(tr("Estimates with their 1σ uncertainty, what the data can and cannot determine, and the fit per measurement."));
        using P = ParameterRow;
        const Qt::Alignment right = Qt::AlignRight | Qt::AlignVCenter;
        m_model = new RecordTableModel<P>(
            {
                {tr("Stage"), [](const P& p) { return QString::number(p.stage); }, [](const P& p) { return p.stage; }, right},
                {tr("Parameter"), [](const P& p) { return p.name; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
                {tr("Estimate ± 1σ"), [](const P& p) { return u"%1 ± %2 %3"_s.arg(num(p.estimate, 2), num(p.sigma, 2), p.unit); },
                 [](const P& p) { return p.estimate; }, right},
                {tr("Meaning"), [](const P& p) { return p.meaning; }, {}, Qt::AlignLeft | Qt::AlignVCenter},
            },
            this);
        m_table = new QTableView(this);
        m_table->setModel(m_model);
        m_table->verticalHeader()->hide();
        m_table->horizontalHeader()->setStretchLastSection(true);
        m_table->setSortingEnabled(false);
        m_identifiability = new QTextBrowser(this);
        m_identifiability->setObjectName(u"identifiability"_s);
        m_residuals->setMinimumHeight(170);
        m_bars = new QCPBars(m_residuals->xAxis, m_residuals->yAxis);
        m_bars->setBrush(QColor(0x1f, 0x77, 0xb4));
        m_bars->setPen(Qt::NoPen);
        m_bars->setName(tr("residual"));
        m_outlierBars = new QCPBars(m_residuals->xAxis, m_residuals->yAxis);
        m_outlierBars->setBrush(QColor(0xd6, 0x27, 0x28));
        m_outlierBars->setPen(Qt::NoPen);
        m_outlierBars->setName(tr("outlier"));
        m_residuals->xAxis->setLabel(tr("Measurement"));
        m_residuals->yAxis->setLabel(tr("Stage-1 residual (µm)"));
        m_residuals->legend->setVisible(true);
        m_residuals->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);

        auto* top = new QHBoxLayout;
        top->addWidget(m_table, 3);
        top->addWidget(m_identifiability, 2);
        auto* layout = new QVBoxLayout(this);
        layout->addLayout(top, 3);
        layout->addWidget(m_residuals, 2);
    }

    void initializePage() override
    {
        const auto& s = cw()->state();
        if (!s.summary)
            return;
        const auto& sum = *s.summary;
        QList<ParameterRow> rows;
        auto addStage = [&](const solver::StageReport& stage, int number) {
            for (std::size_t i = 0; i < stage.names.size(); ++i) {
                ParameterRow r;
                r.stage = number;
                r.name = QString::fromStdString(stage.names[i]);
                r.estimate = i < stage.estimate.size() ? stage.estimate[i] : 0;
                r.sigma = i < stage.sigma.size() ? stage.sigma[i] : 0;
                if (const auto* info = infoOf(stage.names[i])) {
                    r.unit = qs(model::unitSymbol(info->unit));
                    r.meaning = qs(info->meaning);
                }
                rows << r;
            }
        };
        addStage(sum.stage1, 1);
        addStage(sum.stage2, 2);
        m_model->setRecords(rows);
        m_table->resizeColumnsToContents();

        QString html;
        auto describe = [&](const solver::StageReport& stage, int number) {
            html += tr("<p><b>Stage %1</b>: rank %2 of %3 parameters from %4 measurements; residual %5 µm RMS; %6 after %7 iterations.</p>")
                        .arg(number)
                        .arg(stage.rank)
                        .arg(stage.parameters)
                        .arg(stage.measurements)
                        .arg(num(stage.residualRmsUm, 3))
                        .arg(stage.termination ? QString::fromLatin1(solver::terminationName(*stage.termination)) : QString())
                        .arg(stage.iterations);
            if (!stage.unidentifiable.empty()) {
                html += tr("<p>%1 combinations cannot be identified from this data:</p><ol>").arg(stage.unidentifiable.size());
                for (const auto& c : stage.unidentifiable)
                    html += u"<li>"_s + explainCombination(c).toHtmlEscaped() + u"</li>"_s;
                html += u"</ol>"_s;
            }
            if (!stage.outliers.empty()) {
                QStringList list;
                for (int o : stage.outliers)
                    list << QString::number(o);
                html += tr("<p style='color:#b00020'>Outliers (residual above %1 σ̂): measurements %2. Check the bar seating at these poses.</p>")
                            .arg(QLocale().toString(cw()->state().identification.outlierSigmas, 'g', 3))
                            .arg(list.join(u", "_s));
            }
        };
        describe(sum.stage1, 1);
        if (sum.stage2.parameters > 0)
            describe(sum.stage2, 2);
        m_identifiability->setHtml(html);

        QVector<double> keys, values, outlierKeys, outlierValues;
        const auto& r = sum.stage1.residualsUm;
        for (std::size_t i = 0; i < r.size(); ++i) {
            const int row = int(i) + 1;
            const bool outlier = std::find(sum.stage1.outliers.begin(), sum.stage1.outliers.end(), row) != sum.stage1.outliers.end();
            (outlier ? outlierKeys : keys) << row;
            (outlier ? outlierValues : values) << r[i];
        }
        m_bars->setData(keys, values);
        m_outlierBars->setData(outlierKeys, outlierValues);
        m_residuals->rescaleAxes();
        m_residuals->xAxis->setRange(0, double(r.size()) + 1);
        const QCPRange y = m_residuals->yAxis->range();
        const double span = std::max({std::abs(y.lower), std::abs(y.upper), 1e-3});
        m_residuals->yAxis->setRange(-1.15 * span, 1.15 * span);
        m_residuals->replot();
    }

    RecordTableModel<ParameterRow>* m_model;
    QTableView* m_table;
    QTextBrowser* m_identifiability;
    QCustomPlot* m_residuals;
    QCPBars *m_bars, *m_outlierBars;
};

// ---------------------------------------------------------------------------------------------
// 6. Verify

class VerifyPageW final : public PageBase {
public:
    explicit VerifyPageW(QWidget* parent = nullptr) : PageBase(parent), m_viewer(new CircularReportViewer(this))
    {
        setTitle(tr("Verify with circular tests"));
        setSubTitle(tr("ISO 230-4 circular test before and after compensation, overlaid."));
        m_status = new QLabel(this);
        m_status->setWordWrap(true);
        m_status->setObjectName(u"verifyStatus"_s);
        auto* layout = new QVBoxLayout(this);
        layout->addWidget(m_status);
        layout->addWidget(m_viewer, 1);
        connect(m_viewer, &CircularReportViewer::traceImported, this, [this](const storage::CircularTestRecord& record) {
            auto& tests = cw()->state().measuredTests;
            tests.append(record);
            m_status->setText(tests.size() == 1 ? tr("Imported “%1” as the test before compensation. Import the test after "
                                                     "compensation to compare.")
                                                      .arg(record.label)
                                                : tr("Comparing “%1” (before) with “%2” (after).").arg(tests.first().label, tests.last().label));
        });
    }

    void initializePage() override
    {
        auto& s = cw()->state();
        if (s.verification) {
            show(*s.verification);
            return;
        }
        if (!s.summary)
            return;
        if (!s.source.truth) {
            m_status->setText(tr("This session was measured on the machine: run the circular test there before and after loading the "
                                 "parameter file, and import both traces here (Import trace…)."));
            return;
        }
        if (m_job) {
            // Back and Next again while the tests run: the running job is for this very result.
            if (m_jobGeneration == s.resultsGeneration) {
                m_status->setText(tr("Running the circular tests on the virtual prototype…"));
                return;
            }
            retireJob(m_job.data(), this);
            m_job = nullptr;
        }
        core::VerificationJobParams params;
        params.truth = {s.profile.geometry, *s.source.truth};
        params.compensation = {s.profile.geometry, s.summary->estimate};
        auto* job = new core::VerificationJob(params, this);
        m_job = job;
        m_jobGeneration = s.resultsGeneration;
        connect(job, &core::VerificationJob::finished, this, [this, job](const core::VerificationResult& result) {
            cw()->state().verification = result;
            show(result);
            finish(job);
        });
        connect(job, &core::VerificationJob::failed, this, [this, job](const QString& message) {
            m_status->setText(tr("<span style='color:#b00020'>%1</span>").arg(message.toHtmlEscaped()));
            finish(job);
        });
        m_status->setText(tr("Running the circular tests on the virtual prototype…"));
        job->start();
        emit completeChanged();
    }

    bool isComplete() const override { return !m_job; }

    /// Each job deletes only itself: a newer one may already be running.
    void finish(core::VerificationJob* job)
    {
        job->deleteLater();
        if (m_job == job)
            m_job = nullptr;
        emit completeChanged();
    }

    void show(const core::VerificationResult& result)
    {
        auto record = [](const solver::CircleSimulation& sim, const QString& label) {
            storage::CircularTestRecord r;
            r.label = label;
            r.created = QDateTime::currentDateTimeUtc();
            r.mode = u"actuators"_s;
            r.instrument = trw("virtual ball-bar");
            r.trace = sim.trace;
            return r;
        };
        const auto set = m_viewer->setTests({record(result.before, tr("Before")), record(result.after, tr("After"))});
        m_status->setText(
            set ? tr("G before %1 µm, after %2 µm; largest tool-tip error after rigid alignment %3 µm → %4 µm.")
                      .arg(num(result.before.analysis.G_um, 2), num(result.after.analysis.G_um, 2), num(result.before.rigidMaxUm, 2),
                           num(result.after.rigidMaxUm, 2))
                : set.error());
    }

    CircularReportViewer* m_viewer;
    QLabel* m_status;
    QPointer<core::VerificationJob> m_job;
    int m_jobGeneration = 0;
};

// ---------------------------------------------------------------------------------------------
// 7. Save and export

class SavePageW final : public PageBase {
public:
    explicit SavePageW(CircularReportViewer* viewer, QWidget* parent = nullptr) : PageBase(parent), m_viewer(viewer)
    {
        setTitle(tr("Save and export"));
        setSubTitle(tr("Store the session and its calibration in the database, write the parameter file and the PDF report."));
        m_store = new QCheckBox(tr("Store session, calibration and circular tests in the &database"), this);
        m_store->setChecked(true);
        m_writeParams = new QCheckBox(tr("Write the &parameter file (hybridcal-params/1):"), this);
        m_writeParams->setChecked(true);
        m_paramsPath = new QLineEdit(this);
        m_paramsPath->setObjectName(u"paramsPath"_s);
        m_writePdf = new QCheckBox(tr("Write the PDF &report:"), this);
        m_writePdf->setChecked(true);
        m_pdfPath = new QLineEdit(this);
        m_pdfPath->setObjectName(u"pdfPath"_s);
        m_status = new QLabel(this);
        m_status->setWordWrap(true);
        m_status->setObjectName(u"saveStatus"_s);
        auto* form = new QFormLayout(this);
        form->addRow(m_store);
        form->addRow(m_writeParams, m_paramsPath);
        form->addRow(m_writePdf, m_pdfPath);
        form->addRow(m_status);
        setButtonText(QWizard::FinishButton, tr("&Save and finish"));
    }

    void initializePage() override
    {
        const auto& s = cw()->state();
        // Named after the profile and the time, so the previous calibration's files survive;
        // a path the user typed is kept.
        const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
        if (!m_paramsPath->isModified())
            m_paramsPath->setText(QDir(docs).filePath(defaultOutputName(s.profile.name, u"json"_s)));
        if (!m_pdfPath->isModified())
            m_pdfPath->setText(QDir(docs).filePath(defaultOutputName(s.profile.name, u"pdf"_s)));
        const bool haveDb = cw()->database() != nullptr;
        m_store->setEnabled(haveDb);
        if (!haveDb) {
            m_store->setChecked(false);
            m_store->setToolTip(tr("No database is open: the calibration can only be written to files."));
        }
        if (s.summary)
            m_status->setText(tr("<b>To be saved</b><br>%1%2")
                                  .arg(summaryText(s).toHtmlEscaped(),
                                       haveDb ? QString() : tr("<br>No database is open: nothing will be stored in a database.")));
    }

    bool validatePage() override
    {
        auto* w = cw();
        auto& s = w->state();
        QStringList done, problems;
        if (!s.summary) {
            m_status->setText(tr("Nothing to save: the identification has not finished."));
            return false;
        }
        if (m_store->isChecked() && !w->database())
            problems << tr("no database is open, so the session and calibration were not stored");
        else if (m_store->isChecked() && s.savedCalibrationId == 0) {
            if (auto r = store(*w->database(), s); r)
                done << tr("stored as session %1, calibration %2").arg(s.savedSessionId).arg(s.savedCalibrationId);
            else
                problems << r.error();
        } else if (m_store->isChecked())
            done << tr("already stored as session %1, calibration %2").arg(s.savedSessionId).arg(s.savedCalibrationId);
        else if (!w->database())
            done << tr("not stored in a database (none is open)");
        if (m_writeParams->isChecked()) {
            storage::ParameterFileContent content;
            content.values = s.summary->estimate;
            content.uncertainty = s.summary->sigma;
            content.metadata.insert(u"profile"_s, s.profile.name);
            content.metadata.insert(u"created"_s, QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
            if (auto r = storage::writeParameterFile(m_paramsPath->text(), content); r)
                done << tr("parameters written to %1").arg(QDir::toNativeSeparators(m_paramsPath->text()));
            else
                problems << r.error().toString();
        }
        if (m_writePdf->isChecked()) {
            m_viewer->setMachineName(s.profile.name);
            m_viewer->setCalibrationSummary(summaryText(s));
            if (m_viewer->testCount() == 0)
                problems << tr("the PDF report needs the circular tests of the Verify page");
            else if (auto r = m_viewer->exportPdf(m_pdfPath->text()); r)
                done << tr("report written to %1").arg(QDir::toNativeSeparators(m_pdfPath->text()));
            else
                problems << r.error();
        }
        if (!problems.isEmpty()) {
            m_status->setText(u"<span style='color:#b00020'>%1</span><br>%2"_s.arg(problems.join(u"; "_s).toHtmlEscaped(), done.join(u"; "_s)));
            return false;
        }
        m_status->setText(done.join(u"; "_s));
        if (s.savedCalibrationId)
            emit w->saved(s.savedSessionId, s.savedCalibrationId);
        return true;
    }

    static QString summaryText(const CalibrationState& s)
    {
        const auto& a = s.summary->stage1;
        const auto& b = s.summary->stage2;
        const Eigen::Vector3d centre = s.session ? s.session->centre : s.centre;
        return trw("Session of %1 poses on “%2”, centre (%3, %4, %5) mm, bar %6 mm. Stage 1: rank %7 of %8, residual %9 µm RMS. "
                   "Stage 2: rank %10 of %11, residual %12 µm RMS. %13")
            .arg(s.session ? int(s.session->measurements.size()) : 0)
            .arg(s.profile.name)
            .arg(num(centre.x(), 1), num(centre.y(), 1), num(centre.z(), 1), num(sessionBarLength(s), 3))
            .arg(a.rank)
            .arg(a.parameters)
            .arg(num(a.residualRmsUm, 3))
            .arg(b.rank)
            .arg(b.parameters)
            .arg(num(b.residualRmsUm, 3))
            .arg(QString::fromStdString(s.summary->message));
    }

    static std::expected<void, QString> store(storage::Database& db, CalibrationState& s)
    {
        qint64 sessionIdWritten = 0, calibrationIdWritten = 0;
        auto written = db.write([&]() -> std::expected<void, storage::StorageError> {
                     storage::SessionRecord session;
                     session.profileId = s.profile.id;
                     session.operatorName = s.operatorName;
                     session.centre = s.session->centre;
                     session.barLengthMm = sessionBarLength(s);
                     session.temperatureC = s.temperatureC;
                     if (s.source.kind == storage::SessionSource::Kind::Imported) {
                         // The file describes the session; the plan page had no part in it.
                         session.planning.plan = u"imported"_s;
                         session.planning.points = int(s.session->measurements.size());
                         session.planning.radiusMm = session.barLengthMm;
                         session.planning.tiltLimitDeg = 0;
                     } else {
                         session.planning.plan = s.planOptions.kind == solver::PlanKind::Optimal ? u"optimal"_s : u"paper"_s;
                         session.planning.points = s.planOptions.points;
                         session.planning.radiusMm = s.planOptions.radius;
                         session.planning.tiltLimitDeg = s.planOptions.tiltLimitDeg;
                     }
                     session.source = s.source;
                     for (const auto& m : s.session->measurements)
                         session.rows.append({m, false, {}});
                     auto sessionId = storage::SessionRepository(db).add(session);
                     if (!sessionId)
                         return std::unexpected(sessionId.error());
                     storage::CalibrationRecord cal;
                     cal.sessionId = *sessionId;
                     cal.estimate = s.summary->estimate;
                     cal.sigma = s.summary->sigma;
                     cal.stage1Rank = s.summary->stage1.rank;
                     cal.stage2Rank = s.summary->stage2.rank;
                     cal.stage1ResidualRmsUm = s.summary->stage1.residualRmsUm;
                     cal.stage2ResidualRmsUm = s.summary->stage2.residualRmsUm;
                     cal.reportJson = QJsonDocument(core::calibrationReportJson(*s.summary)).toJson(QJsonDocument::Compact);
                     auto calId = storage::CalibrationRepository(db).add(cal);
                     if (!calId)
                         return std::unexpected(calId.error());
                     if (s.verification) {
                         for (int i = 0; i < 2; ++i) {
                             const auto& sim = i == 0 ? s.verification->before : s.verification->after;
                             storage::CircularTestRecord t;
                             t.profileId = s.profile.id;
                             if (i == 1)
                                 t.calibrationId = *calId;
                             t.label = i == 0 ? trw("before") : trw("after");
                             t.created = QDateTime::currentDateTimeUtc();
                             t.mode = u"actuators"_s;
                             t.instrument = trw("virtual ball-bar");
                             t.trace = sim.trace;
                             const auto& a = sim.analysis;
                             t.figures = {a.G_um, a.G_bidirectional_um, a.minimumZoneG_um, a.F_max_um, a.F_min_um,
                                          a.centreOffsetUm.x(), a.centreOffsetUm.y(), a.hysteresis_um};
                             if (auto id = storage::CircularTestRepository(db).add(t); !id)
                                 return std::unexpected(id.error());
                         }
                     }
                     for (int i = 0; i < s.measuredTests.size(); ++i) {
                         storage::CircularTestRecord t = s.measuredTests[i];
                         t.profileId = s.profile.id;
                         const bool after = i > 0 && i == s.measuredTests.size() - 1;
                         if (after)
                             t.calibrationId = *calId;
                         if (auto a = solver::analyseTrace(t.trace))
                             t.figures = {a->G_um, a->G_bidirectional_um, a->minimumZoneG_um, a->F_max_um, a->F_min_um,
                                          a->centreOffsetUm.x(), a->centreOffsetUm.y(), a->hysteresis_um};
                         if (auto id = storage::CircularTestRepository(db).add(t); !id)
                             return std::unexpected(id.error());
                     }
                     sessionIdWritten = *sessionId;
                     calibrationIdWritten = *calId;
                     return {};
                 });
        if (!written)
            return std::unexpected(written.error().toString());
        // Only once committed: a rolled-back write must be retried on the next press.
        s.savedSessionId = sessionIdWritten;
        s.savedCalibrationId = calibrationIdWritten;
        return {};
    }

    CircularReportViewer* m_viewer;
    QCheckBox *m_store, *m_writeParams, *m_writePdf;
    QLineEdit *m_paramsPath, *m_pdfPath;
    QLabel* m_status;
};

// ---------------------------------------------------------------------------------------------

CalibrationWizard::CalibrationWizard(const QList<storage::MachineProfile>& profiles, storage::Database* db, QWidget* parent)
    : QWizard(parent), m_profiles(profiles), m_db(db)
{
    setWindowTitle(tr("Guided calibration"));
    setObjectName(u"CalibrationWizard"_s);
    setWizardStyle(QWizard::ModernStyle);
    setOption(QWizard::NoBackButtonOnLastPage, false);
    setOption(QWizard::HaveHelpButton, false);
    setPage(SetupPage, new SetupPageW);
    setPage(PlanPage, new PlanPageW);
    setPage(AcquirePage, new AcquirePageW);
    setPage(IdentifyPage, new IdentifyPageW);
    setPage(ReviewPage, new ReviewPageW);
    auto* verify = new VerifyPageW;
    setPage(VerifyPage, verify);
    setPage(SavePage, new SavePageW(verify->m_viewer));
    if (!m_profiles.isEmpty())
        m_state.profile = m_profiles.first();
    resize(1100, 760);
}

void CalibrationWizard::reject()
{
    if (m_state.hasUnsavedCalibration()) {
        const QString question = tr("The calibration has not been saved. Close the wizard and discard it?");
        const bool discard = m_confirm ? m_confirm(question)
                                       : QMessageBox::question(this, windowTitle(), question, QMessageBox::Discard | QMessageBox::Cancel,
                                                               QMessageBox::Cancel)
                                             == QMessageBox::Discard;
        if (!discard)
            return;
    }
    if (auto* identify = dynamic_cast<IdentifyPageW*>(page(IdentifyPage)); identify && identify->m_job) {
        retireJob(identify->m_job.data(), identify);
        identify->m_job = nullptr;
    }
    if (auto* verify = dynamic_cast<VerifyPageW*>(page(VerifyPage)); verify && verify->m_job) {
        retireJob(verify->m_job.data(), verify);
        verify->m_job = nullptr;
    }
    QWizard::reject();
}

void CalibrationWizard::selectProfile(qint64 id)
{
    for (const auto& p : m_profiles)
        if (p.id == id)
            m_state.profile = p;
}

} // namespace hc::ui
