#include "ui/ProfileEditor.h"

#include "ui/NumberList.h"

#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

/// The bar lengths typed by the user, in the window's number notation (NumberList).
QList<double> parseLengths(const QString& text, bool* ok)
{
    const auto values = parseNumberList(text);
    *ok = values.has_value();
    for (const double v : values.value_or(QList<double>()))
        if (!(v > 0))
            *ok = false;
    return *ok ? *values : QList<double>();
}

/// A limit typed by the user: nothing when blank (no limit), one positive number in the window's
/// notation, else `*ok` is false.
std::optional<double> parseLimit(const QString& text, bool* ok)
{
    const auto values = parseNumberList(text);
    *ok = values && values->size() <= 1 && (values->isEmpty() || (values->front() > 0 && std::isfinite(values->front())));
    return *ok && !values->isEmpty() ? std::optional(values->front()) : std::nullopt;
}

QString limitText(const std::optional<double>& limit)
{
    return limit ? formatNumberList({*limit}) : QString();
}

/// The limits' fields as the profile holds them.
struct LimitSlot {
    const char* key;
    int count;
};
constexpr LimitSlot kLimitSlots[] = {{ProfileField::LimitG, 1},      {ProfileField::LimitGb, 1},       {ProfileField::LimitH, 1},
                                     {ProfileField::LimitBacklash, 5}, {ProfileField::LimitLag, 5}, {ProfileField::LimitCyclic, 1}};

std::optional<double>& limitOf(model::Tolerances& t, const char* key, int axis)
{
    const QLatin1StringView k(key);
    if (k == QLatin1StringView(ProfileField::LimitG))
        return t.G_um;
    if (k == QLatin1StringView(ProfileField::LimitGb))
        return t.G_bidirectional_um;
    if (k == QLatin1StringView(ProfileField::LimitH))
        return t.H_um;
    if (k == QLatin1StringView(ProfileField::LimitBacklash))
        return t.backlash[static_cast<std::size_t>(axis)];
    if (k == QLatin1StringView(ProfileField::LimitLag))
        return t.lagMs[static_cast<std::size_t>(axis)];
    return t.cyclicUm;
}

} // namespace

QMap<QString, QString> validateProfile(const storage::MachineProfile& profile)
{
    QMap<QString, QString> errors;
    const model::MachineGeometry& g = profile.geometry;
    if (profile.name.trimmed().isEmpty())
        errors[QString::fromLatin1(ProfileField::Name)] = ProfileEditor::tr("Give the profile a name.");
    const auto positive = [&](const char* key, double v, const QString& what) {
        if (!(v > 0) || !std::isfinite(v))
            errors[QString::fromLatin1(key)] = ProfileEditor::tr("%1 must be a positive length in mm.").arg(what);
    };
    positive(ProfileField::Ra, g.ra, ProfileEditor::tr("The base radius r_a"));
    positive(ProfileField::Rb, g.rb, ProfileEditor::tr("The platform radius r_b"));
    positive(ProfileField::L0, g.L0, ProfileEditor::tr("L0"));
    positive(ProfileField::L1, g.L1, ProfileEditor::tr("L1"));
    positive(ProfileField::L2, g.L2, ProfileEditor::tr("L2"));
    positive(ProfileField::D0, g.d0, ProfileEditor::tr("The retracted actuator length"));
    if (!(g.stroke > 0))
        errors[QString::fromLatin1(ProfileField::Stroke)] = ProfileEditor::tr("The stroke must be greater than 0 mm.");
    if (!(g.wristLimitDeg > 0) || g.wristLimitDeg > 180)
        errors[QString::fromLatin1(ProfileField::WristLimit)] = ProfileEditor::tr("The wrist limit must be between 0° and 180°.");
    if (!(profile.ballbar.accuracyUm > 0))
        errors[QString::fromLatin1(ProfileField::Accuracy)] = ProfileEditor::tr("The ball-bar accuracy must be a positive number of µm.");
    // Measurement programs (machine-io §1-§2).
    const storage::ProgramSettings& program = profile.program;
    if (const std::string why = program.letters().problem(); program.axisLetters.size() != 5 || !why.empty())
        errors[QString::fromLatin1(ProfileField::AxisLetters)] =
            program.axisLetters.size() != 5
                ? ProfileEditor::tr("Give five axis letters, for d1 d2 d3 θ4 θ5 (e.g. UVWAB).")
                : ProfileEditor::tr("The axis letters must be five different capital letters other than G M F P N S T O.");
    if (!model::captureCodeProblem(program.captureCode.toStdString()).empty())
        errors[QString::fromLatin1(ProfileField::CaptureCode)] =
            ProfileEditor::tr("The capture code must be the instrument's M code, e.g. M100 (not M00, M01, M02 or M30).");
    if (!(program.dwellSeconds >= 0) || program.dwellSeconds > 3600)
        errors[QString::fromLatin1(ProfileField::Dwell)] = ProfileEditor::tr("The dwell must be between 0 and 3600 s.");
    if (!(program.feedMmPerMin > 0) || program.feedMmPerMin > 1e5)
        errors[QString::fromLatin1(ProfileField::Feed)] = ProfileEditor::tr("The feed must be between 0 and 100000 mm/min.");
    if (!(profile.screwPitchMm > 0) || profile.screwPitchMm > storage::kMaxScrewPitchMm)
        errors[QString::fromLatin1(ProfileField::ScrewPitch)] = ProfileEditor::tr("The screw pitch must be between 0 and 1000 mm.");
    if (profile.ballbar.nominalLengthsMm.isEmpty())
        errors[QString::fromLatin1(ProfileField::BarLengths)] = ProfileEditor::tr("List at least one bar length in mm, e.g. 100; 150; 300.");
    // Reference pose: platform at p0 = (0, 0, L0), every leg at its retracted length d_i0.
    if (!errors.contains(QString::fromLatin1(ProfileField::D0)) && !errors.contains(QString::fromLatin1(ProfileField::L0)) &&
        !errors.contains(QString::fromLatin1(ProfileField::Ra)) && !errors.contains(QString::fromLatin1(ProfileField::Rb))) {
        const double leg = std::hypot(g.ra - g.rb, g.L0);
        if (std::abs(leg - g.d0) > 0.01)
            errors[QString::fromLatin1(ProfileField::D0)] =
                ProfileEditor::tr("The reference pose is not reachable: with these radii and L0 the legs measure %1 mm there, "
                          "not %2 mm.")
                    .arg(QLocale().toString(leg, 'f', 3), QLocale().toString(g.d0, 'f', 3));
    }
    return errors;
}

ProfileEditor::ProfileEditor(QWidget* parent) : QWidget(parent)
{
    auto* content = new QWidget;
    auto* form = new QFormLayout(content);
    form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);

    m_name = new QLineEdit(content);
    m_name->setPlaceholderText(tr("e.g. Prototype, cell 3"));
    auto* nameRow = new QWidget(content);
    auto* nameLayout = new QHBoxLayout(nameRow);
    nameLayout->setContentsMargins(0, 0, 0, 0);
    auto* nameMessage = new QLabel(nameRow);
    m_name->setParent(nameRow);
    nameLayout->addWidget(m_name, 1);
    nameLayout->addWidget(nameMessage, 1);
    m_messages.insert(QString::fromLatin1(ProfileField::Name), nameMessage);
    form->addRow(tr("&Name:"), nameRow);

    auto* geometryTitle = new QLabel(tr("<b>Geometry (paper Table 3)</b>"), content);
    form->addRow(geometryTitle);
    addLength(form, QString::fromLatin1(ProfileField::Ra), tr("Base radius r_a:"), tr("Radius of the base joints a_i"), 5000);
    addLength(form, QString::fromLatin1(ProfileField::Rb), tr("Platform radius r_b:"), tr("Radius of the platform joints b_i"), 5000);
    addLength(form, QString::fromLatin1(ProfileField::L0), tr("L0:"), tr("Central U joint to platform centre"), 5000);
    addLength(form, QString::fromLatin1(ProfileField::L1), tr("L1:"), tr("Platform centre to wrist centre"), 5000);
    addLength(form, QString::fromLatin1(ProfileField::L2), tr("L2:"), tr("Wrist centre to tool tip"), 5000);
    form->addRow(new QLabel(tr("<b>Strokes and limits</b>"), content));
    addLength(form, QString::fromLatin1(ProfileField::D0), tr("Retracted actuator length d_i0:"), tr("Actuator length at the reference pose"), 10000);
    addLength(form, QString::fromLatin1(ProfileField::Stroke), tr("Stroke:"), tr("Actuator travel beyond d_i0"), 10000);
    QDoubleSpinBox* wrist = addLength(form, QString::fromLatin1(ProfileField::WristLimit), tr("Wrist limit |θ5|:"), tr("Largest tilt of the wrist"), 360);
    wrist->setSuffix(tr(" °"));
    m_reference = new QLabel(content);
    m_reference->setWordWrap(true);
    // Two lines whatever the form's height: a tall window must not squeeze the wrapped text.
    m_reference->setMinimumHeight(2 * m_reference->fontMetrics().lineSpacing());
    form->addRow(tr("Reference pose:"), m_reference);

    form->addRow(new QLabel(tr("<b>Ball-bar instrument</b>"), content));
    m_instrument = new QLineEdit(content);
    form->addRow(tr("&Model:"), m_instrument);
    QDoubleSpinBox* accuracy = addLength(form, QString::fromLatin1(ProfileField::Accuracy), tr("Accuracy:"), tr("± length accuracy of the bar"), 100);
    accuracy->setSuffix(tr(" µm"));
    accuracy->setDecimals(2);
    m_barLengths = new QLineEdit(content);
    m_barLengths->setObjectName(QString::fromLatin1(ProfileField::BarLengths));
    m_barLengths->setToolTip(tr("Nominal bar lengths available, separated by semicolons"));
    auto* lengthsRow = new QWidget(content);
    auto* lengthsLayout = new QHBoxLayout(lengthsRow);
    lengthsLayout->setContentsMargins(0, 0, 0, 0);
    auto* lengthsMessage = new QLabel(lengthsRow);
    m_barLengths->setParent(lengthsRow);
    lengthsLayout->addWidget(m_barLengths, 1);
    lengthsLayout->addWidget(lengthsMessage, 1);
    m_messages.insert(QString::fromLatin1(ProfileField::BarLengths), lengthsMessage);
    form->addRow(tr("Bar lengths (mm):"), lengthsRow);
    form->addRow(new QLabel(tr("<b>Measurement programs</b>"), content));
    m_axisLetters = addText(form, QString::fromLatin1(ProfileField::AxisLetters), tr("&Axis letters:"),
                            tr("The controller's addresses of d1 d2 d3 θ4 θ5, e.g. UVWAB"));
    m_axisLetters->setMaxLength(5);
    m_captureCode = addText(form, QString::fromLatin1(ProfileField::CaptureCode), tr("&Capture code:"),
                            tr("The M code that makes the ball-bar record a pose, e.g. M100"));
    QDoubleSpinBox* dwell = addLength(form, QString::fromLatin1(ProfileField::Dwell), tr("Dwell at each pose:"),
                                      tr("G04 at each pose before the capture"), 3600);
    dwell->setSuffix(tr(" s"));
    dwell->setDecimals(2);
    QDoubleSpinBox* feed = addLength(form, QString::fromLatin1(ProfileField::Feed), tr("Transit feed:"),
                                     tr("Tool-tip feed between poses, with the ball-bar attached"), 100000);
    feed->setSuffix(tr(" mm/min"));
    feed->setDecimals(0);
    form->addRow(new QLabel(tr("<b>Circular-test tolerances</b>"), content));
    auto* limitsHint = new QLabel(tr("Acceptance limits of the circular test; leave a field empty for no limit."), content);
    limitsHint->setWordWrap(true);
    form->addRow(limitsHint);
    addLimits(form, QString::fromLatin1(ProfileField::LimitG), tr("Circularity G (µm):"), tr("Largest G of either direction"), 1);
    addLimits(form, QString::fromLatin1(ProfileField::LimitGb), tr("Bidirectional G(b) (µm):"), tr("Largest bidirectional circularity"), 1);
    addLimits(form, QString::fromLatin1(ProfileField::LimitH), tr("Hysteresis H (µm):"), tr("Largest hysteresis between the directions"), 1);
    addLimits(form, QString::fromLatin1(ProfileField::LimitBacklash), tr("Backlash d1 d2 d3 θ4 θ5:"),
              tr("Largest backlash of each axis: µm for d1 d2 d3, arc seconds for θ4 θ5"), 5);
    addLimits(form, QString::fromLatin1(ProfileField::LimitLag), tr("Relative lag d1 d2 d3 θ4 θ5 (ms):"),
              tr("Largest servo lag of each axis relative to d1, either sign"), 5);
    addLimits(form, QString::fromLatin1(ProfileField::LimitCyclic), tr("Cyclic error (µm):"),
              tr("Largest cyclic screw error of any actuator"), 1);
    QDoubleSpinBox* pitch = addLength(form, QString::fromLatin1(ProfileField::ScrewPitch), tr("Actuator screw pitch:"),
                                      tr("Pitch P of the actuators' screws: the period of their cyclic error"), 1000);
    pitch->setMinimum(0);
    m_notes = new QPlainTextEdit(content);
    m_notes->setMaximumHeight(70);
    form->addRow(tr("N&otes:"), m_notes);

    for (QLabel* label : std::as_const(m_messages)) {
        label->setStyleSheet(u"color: #b00020;"_s);
        label->setWordWrap(true);
        label->setMinimumWidth(200);
        label->hide();
    }

    auto* scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);

    m_new = new QPushButton(QIcon::fromTheme(u"document-new"_s), tr("&New"), this);
    m_save = new QPushButton(QIcon::fromTheme(u"document-save"_s), tr("&Save"), this);
    m_duplicate = new QPushButton(QIcon::fromTheme(u"edit-copy"_s), tr("D&uplicate"), this);
    m_delete = new QPushButton(QIcon::fromTheme(u"edit-delete"_s), tr("&Delete…"), this);
    m_revert = new QPushButton(QIcon::fromTheme(u"document-revert"_s), tr("&Revert"), this);
    m_revert->setObjectName(u"profileRevert"_s);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_new);
    buttons->addStretch(1);
    buttons->addWidget(m_duplicate);
    buttons->addWidget(m_delete);
    buttons->addWidget(m_revert);
    buttons->addWidget(m_save);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 0, 0, 0);
    layout->addWidget(scroll, 1);
    layout->addLayout(buttons);

    connect(m_name, &QLineEdit::textChanged, this, &ProfileEditor::revalidate);
    connect(m_instrument, &QLineEdit::textChanged, this, &ProfileEditor::revalidate);
    connect(m_barLengths, &QLineEdit::textChanged, this, &ProfileEditor::revalidate);
    connect(m_notes, &QPlainTextEdit::textChanged, this, &ProfileEditor::revalidate);
    connect(m_save, &QPushButton::clicked, this, [this]() {
        if (isValid())
            emit saveRequested(profile());
    });
    connect(m_duplicate, &QPushButton::clicked, this, [this]() { emit duplicateRequested(m_loaded); });
    connect(m_delete, &QPushButton::clicked, this, [this]() { emit deleteRequested(m_loaded); });
    connect(m_new, &QPushButton::clicked, this, [this]() { emit newRequested(); });
    connect(m_revert, &QPushButton::clicked, this, [this]() {
        if (m_loaded.id == 0)
            emit cancelNewRequested();
        else
            setProfile(m_loaded); // the stored values again
    });
    setProfile(storage::MachineProfile{});
}

QDoubleSpinBox* ProfileEditor::addLength(QFormLayout* form, const QString& key, const QString& label, const QString& tip, double max)
{
    auto* box = new QDoubleSpinBox(form->parentWidget());
    box->setRange(-max, max);
    box->setDecimals(3);
    box->setSuffix(tr(" mm"));
    box->setToolTip(tip);
    box->setKeyboardTracking(true);
    // The message sits next to its field, so the technician sees what to fix where.
    auto* row = new QWidget(form->parentWidget());
    auto* rowLayout = new QHBoxLayout(row);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    auto* message = new QLabel(row);
    box->setParent(row);
    box->setMinimumWidth(130);
    box->setMaximumWidth(200);
    rowLayout->addWidget(box, 0, Qt::AlignLeft);
    rowLayout->addWidget(message, 1);
    rowLayout->addStretch(0);
    form->addRow(label, row);
    m_fields.insert(key, box);
    m_messages.insert(key, message);
    connect(box, &QDoubleSpinBox::valueChanged, this, &ProfileEditor::revalidate);
    return box;
}

QLineEdit* ProfileEditor::addText(QFormLayout* form, const QString& key, const QString& label, const QString& tip)
{
    auto* row = new QWidget(form->parentWidget());
    auto* rowLayout = new QHBoxLayout(row);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    auto* edit = new QLineEdit(row);
    edit->setToolTip(tip);
    edit->setMinimumWidth(130);
    edit->setMaximumWidth(200);
    auto* message = new QLabel(row);
    rowLayout->addWidget(edit, 0, Qt::AlignLeft);
    rowLayout->addWidget(message, 1);
    form->addRow(label, row);
    m_messages.insert(key, message);
    connect(edit, &QLineEdit::textChanged, this, &ProfileEditor::revalidate);
    return edit;
}

void ProfileEditor::addLimits(QFormLayout* form, const QString& key, const QString& label, const QString& tip, int count)
{
    auto* row = new QWidget(form->parentWidget());
    auto* rowLayout = new QHBoxLayout(row);
    rowLayout->setContentsMargins(0, 0, 0, 0);
    QList<QLineEdit*> edits;
    for (int i = 0; i < count; ++i) {
        auto* edit = new QLineEdit(row);
        edit->setObjectName(count == 1 ? key : u"%1%2"_s.arg(key).arg(i + 1));
        edit->setToolTip(tip);
        // The five axis fields are narrow: a dash there, the words in the single fields.
        edit->setPlaceholderText(count == 1 ? tr("no limit") : u"—"_s);
        edit->setMinimumWidth(count == 1 ? 130 : 60);
        edit->setMaximumWidth(count == 1 ? 200 : 80);
        rowLayout->addWidget(edit, 0, Qt::AlignLeft);
        connect(edit, &QLineEdit::textChanged, this, &ProfileEditor::revalidate);
        edits << edit;
    }
    auto* message = new QLabel(row);
    rowLayout->addWidget(message, 1);
    form->addRow(label, row);
    m_limits.insert(key, edits);
    m_messages.insert(key, message);
}

void ProfileEditor::setProfile(const storage::MachineProfile& profile)
{
    m_loading = true;
    m_loaded = profile;
    m_name->setText(profile.name);
    const auto& g = profile.geometry;
    m_fields[QString::fromLatin1(ProfileField::Ra)]->setValue(g.ra);
    m_fields[QString::fromLatin1(ProfileField::Rb)]->setValue(g.rb);
    m_fields[QString::fromLatin1(ProfileField::L0)]->setValue(g.L0);
    m_fields[QString::fromLatin1(ProfileField::L1)]->setValue(g.L1);
    m_fields[QString::fromLatin1(ProfileField::L2)]->setValue(g.L2);
    m_fields[QString::fromLatin1(ProfileField::D0)]->setValue(g.d0);
    m_fields[QString::fromLatin1(ProfileField::Stroke)]->setValue(g.stroke);
    m_fields[QString::fromLatin1(ProfileField::WristLimit)]->setValue(g.wristLimitDeg);
    m_fields[QString::fromLatin1(ProfileField::Accuracy)]->setValue(profile.ballbar.accuracyUm);
    m_instrument->setText(profile.ballbar.model);
    m_barLengths->setText(formatNumberList(profile.ballbar.nominalLengthsMm));
    m_axisLetters->setText(profile.program.axisLetters);
    m_captureCode->setText(profile.program.captureCode);
    m_fields[QString::fromLatin1(ProfileField::Dwell)]->setValue(profile.program.dwellSeconds);
    m_fields[QString::fromLatin1(ProfileField::Feed)]->setValue(profile.program.feedMmPerMin);
    m_fields[QString::fromLatin1(ProfileField::ScrewPitch)]->setValue(profile.screwPitchMm);
    model::Tolerances limits = profile.tolerances;
    for (const LimitSlot& slot : kLimitSlots)
        for (int i = 0; i < slot.count; ++i)
            m_limits[QString::fromLatin1(slot.key)][i]->setText(limitText(limitOf(limits, slot.key, i)));
    m_notes->setPlainText(profile.notes);
    m_delete->setEnabled(profile.id != 0);
    m_duplicate->setEnabled(profile.id != 0);
    m_loading = false;
    revalidate();
    setModified(false);
}

storage::MachineProfile ProfileEditor::profile() const
{
    storage::MachineProfile p = m_loaded;
    p.name = m_name->text().trimmed();
    auto value = [this](const char* key) { return m_fields.value(QString::fromLatin1(key))->value(); };
    p.geometry.ra = value(ProfileField::Ra);
    p.geometry.rb = value(ProfileField::Rb);
    p.geometry.L0 = value(ProfileField::L0);
    p.geometry.L1 = value(ProfileField::L1);
    p.geometry.L2 = value(ProfileField::L2);
    p.geometry.d0 = value(ProfileField::D0);
    p.geometry.stroke = value(ProfileField::Stroke);
    p.geometry.wristLimitDeg = value(ProfileField::WristLimit);
    p.ballbar.accuracyUm = value(ProfileField::Accuracy);
    p.ballbar.model = m_instrument->text().trimmed();
    bool ok = false;
    p.ballbar.nominalLengthsMm = parseLengths(m_barLengths->text(), &ok);
    p.program.axisLetters = m_axisLetters->text().trimmed().toUpper();
    p.program.captureCode = m_captureCode->text().trimmed().toUpper();
    p.program.dwellSeconds = value(ProfileField::Dwell);
    p.program.feedMmPerMin = value(ProfileField::Feed);
    p.screwPitchMm = value(ProfileField::ScrewPitch);
    for (const LimitSlot& slot : kLimitSlots)
        for (int i = 0; i < slot.count; ++i) {
            bool limitOk = false;
            limitOf(p.tolerances, slot.key, i) = parseLimit(m_limits[QString::fromLatin1(slot.key)][i]->text(), &limitOk);
        }
    p.notes = m_notes->toPlainText();
    return p;
}

void ProfileEditor::setModified(bool modified)
{
    m_modified = modified;
    m_save->setEnabled(isValid() && (modified || m_loaded.id == 0));
    // A new profile can always be dropped; a stored one reverted once it was edited.
    const bool fresh = m_loaded.id == 0;
    m_revert->setText(fresh ? tr("&Cancel") : tr("&Revert"));
    m_revert->setToolTip(fresh ? tr("Drop the new profile; nothing is stored") : tr("Undo the edits: show the profile as it is stored"));
    m_revert->setEnabled(fresh || modified);
}

QString ProfileEditor::message(const QString& field) const
{
    const QLabel* label = m_messages.value(field);
    return label && !label->isHidden() ? label->text() : QString();
}

void ProfileEditor::revalidate()
{
    if (m_loading)
        return;
    const storage::MachineProfile p = profile();
    m_errors = validateProfile(p);
    bool lengthsOk = false;
    parseLengths(m_barLengths->text(), &lengthsOk);
    if (!lengthsOk)
        m_errors[QString::fromLatin1(ProfileField::BarLengths)] = tr("Bar lengths must be positive numbers in mm separated by semicolons.");
    for (const LimitSlot& slot : kLimitSlots)
        for (QLineEdit* edit : m_limits.value(QString::fromLatin1(slot.key))) {
            bool limitOk = false;
            parseLimit(edit->text(), &limitOk);
            if (!limitOk)
                m_errors[QString::fromLatin1(slot.key)] = tr("A limit is one positive number, e.g. %1; leave it empty for no limit.")
                                                               .arg(QLocale().toString(2.5));
        }
    for (auto it = m_messages.begin(); it != m_messages.end(); ++it) {
        const QString text = m_errors.value(it.key());
        it.value()->setText(text);
        it.value()->setVisible(!text.isEmpty());
    }
    const auto& g = p.geometry;
    m_reference->setText(tr("actuators %1–%2 mm; tool tip at (0, 0, %3) mm")
                             .arg(QLocale().toString(g.actuatorMin(), 'f', 1), QLocale().toString(g.actuatorMax(), 'f', 1),
                                  QLocale().toString(g.toolLengthFromBase(), 'f', 1)));
    setModified(true);
}

} // namespace hc::ui
