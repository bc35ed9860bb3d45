#include "ui/ForeignTraceDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

namespace {

const char kDelimiters[] = {',', ';', '\t', ' '};

QString groupFor(const QString& profileName)
{
    // Slashes would nest groups; the profile's name is kept readable otherwise.
    QString key = profileName;
    key.replace(u'/', u'_').replace(u'\\', u'_');
    return u"foreignTrace/"_s + key;
}

} // namespace

storage::ForeignTraceMapping loadForeignMapping(const QString& profileName)
{
    storage::ForeignTraceMapping m;
    QSettings s;
    s.beginGroup(groupFor(profileName));
    if (!s.contains(u"deviationColumn"_s))
        return m;
    const QString delimiter = s.value(u"delimiter"_s).toString();
    m.delimiter = delimiter.size() == 1 ? delimiter.at(0).toLatin1() : ',';
    m.decimalComma = s.value(u"decimalComma"_s).toBool();
    m.skipLines = s.value(u"skipLines"_s).toInt();
    m.angleColumn = s.value(u"angleColumn"_s, m.angleColumn).toInt();
    m.timeColumn = s.value(u"timeColumn"_s, m.timeColumn).toInt();
    m.startAngleDeg = s.value(u"startAngleDeg"_s).toDouble();
    m.deviationColumn = s.value(u"deviationColumn"_s).toInt();
    m.unit = static_cast<storage::DeviationUnit>(std::clamp(s.value(u"unit"_s).toInt(), 0, 2));
    m.directionColumn = s.value(u"directionColumn"_s, m.directionColumn).toInt();
    m.ccwValue = s.value(u"ccwValue"_s, m.ccwValue).toString();
    m.cwValue = s.value(u"cwValue"_s, m.cwValue).toString();
    m.fileDirection = s.value(u"fileDirection"_s).toString() == u"cw"_s ? model::Direction::Cw : model::Direction::Ccw;
    m.radius = s.value(u"radius"_s, m.radius).toDouble();
    const QString plane = s.value(u"plane"_s).toString();
    m.plane = plane == u"YZ"_s ? model::TestPlane::YZ : plane == u"ZX"_s ? model::TestPlane::ZX : model::TestPlane::XY;
    if (s.contains(u"feed"_s))
        m.feed = s.value(u"feed"_s).toDouble();
    if (storage::mappingProblem(m))
        return {}; // a damaged entry is not used
    return m;
}

void saveForeignMapping(const QString& profileName, const storage::ForeignTraceMapping& m)
{
    QSettings s;
    s.beginGroup(groupFor(profileName));
    s.remove(QString());
    s.setValue(u"delimiter"_s, QString(QLatin1Char(m.delimiter)));
    s.setValue(u"decimalComma"_s, m.decimalComma);
    s.setValue(u"skipLines"_s, m.skipLines);
    s.setValue(u"angleColumn"_s, m.angleColumn);
    s.setValue(u"timeColumn"_s, m.timeColumn);
    s.setValue(u"startAngleDeg"_s, m.startAngleDeg);
    s.setValue(u"deviationColumn"_s, m.deviationColumn);
    s.setValue(u"unit"_s, static_cast<int>(m.unit));
    s.setValue(u"directionColumn"_s, m.directionColumn);
    s.setValue(u"ccwValue"_s, m.ccwValue);
    s.setValue(u"cwValue"_s, m.cwValue);
    s.setValue(u"fileDirection"_s, QString::fromLatin1(model::directionName(m.fileDirection)));
    s.setValue(u"radius"_s, m.radius);
    s.setValue(u"plane"_s, QString::fromLatin1(model::planeName(m.plane)));
    if (m.feed)
        s.setValue(u"feed"_s, *m.feed);
}

ForeignTraceDialog::ForeignTraceDialog(const QString& fileName, QByteArray bytes, const storage::ForeignTraceMapping& initial, QWidget* parent)
    : QDialog(parent), m_fileName(fileName), m_bytes(std::move(bytes))
{
    setWindowTitle(tr("Import another instrument's trace"));
    auto* form = new QFormLayout;
    m_delimiter = new QComboBox(this);
    m_delimiter->addItems({tr("comma"), tr("semicolon"), tr("tab"), tr("blanks")});
    m_decimalComma = new QCheckBox(tr("decimal comma (1,5)"), this);
    auto* separators = new QHBoxLayout;
    separators->addWidget(m_delimiter);
    separators->addWidget(m_decimalComma);
    form->addRow(tr("Delimiter:"), separators);
    m_skip = new QSpinBox(this);
    m_skip->setRange(0, 100000);
    form->addRow(tr("Header lines to skip:"), m_skip);

    m_position = new QComboBox(this);
    m_position->addItems({tr("angle (°)"), tr("time (s)")});
    m_positionColumn = new QSpinBox(this);
    m_positionColumn->setRange(1, 1000);
    auto* position = new QHBoxLayout;
    position->addWidget(m_position);
    position->addWidget(new QLabel(tr("column"), this));
    position->addWidget(m_positionColumn);
    form->addRow(tr("Position:"), position);
    m_feed = new QDoubleSpinBox(this);
    m_feed->setRange(0, 1e6);
    m_feed->setDecimals(1);
    m_feed->setSpecialValueText(tr("not given"));
    m_feed->setSuffix(u" mm/min"_s);
    m_startAngle = new QDoubleSpinBox(this);
    m_startAngle->setRange(-360, 360);
    m_startAngle->setSuffix(u" °"_s);
    auto* timing = new QHBoxLayout;
    timing->addWidget(m_feed);
    timing->addWidget(new QLabel(tr("start angle"), this));
    timing->addWidget(m_startAngle);
    form->addRow(tr("Feed:"), timing);

    m_deviationColumn = new QSpinBox(this);
    m_deviationColumn->setRange(1, 1000);
    m_unit = new QComboBox(this);
    m_unit->addItems({u"µm"_s, u"mm"_s, tr("inch")});
    auto* deviation = new QHBoxLayout;
    deviation->addWidget(new QLabel(tr("column"), this));
    deviation->addWidget(m_deviationColumn);
    deviation->addWidget(m_unit);
    form->addRow(tr("Deviation:"), deviation);

    m_directionColumn = new QSpinBox(this);
    m_directionColumn->setRange(0, 1000);
    m_directionColumn->setSpecialValueText(tr("by file"));
    m_ccw = new QLineEdit(this);
    m_cw = new QLineEdit(this);
    m_fileDirection = new QComboBox(this);
    m_fileDirection->addItems({tr("ccw"), tr("cw")});
    auto* direction = new QHBoxLayout;
    direction->addWidget(new QLabel(tr("column"), this));
    direction->addWidget(m_directionColumn);
    direction->addWidget(new QLabel(tr("ccw ="), this));
    direction->addWidget(m_ccw);
    direction->addWidget(new QLabel(tr("cw ="), this));
    direction->addWidget(m_cw);
    direction->addWidget(new QLabel(tr("whole file:"), this));
    direction->addWidget(m_fileDirection);
    form->addRow(tr("Direction:"), direction);
    // Instruments that write one file per direction: the other direction's file, same layout.
    m_secondFile = new QLineEdit(this);
    m_secondFile->setObjectName(u"secondFile"_s);
    m_secondFile->setPlaceholderText(tr("optional: the file of the other direction (same layout)"));
    m_browseSecond = new QPushButton(tr("Browse…"), this);
    auto* second = new QHBoxLayout;
    second->addWidget(m_secondFile, 1);
    second->addWidget(m_browseSecond);
    form->addRow(tr("Other direction:"), second);
    connect(m_browseSecond, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("The other direction's file"), QFileInfo(m_fileName).absolutePath(),
                                                          tr("Text files (*.txt *.csv *.dat *.tsv);;All files (*)"));
        if (!path.isEmpty())
            m_secondFile->setText(QDir::toNativeSeparators(path));
    });
    connect(m_secondFile, &QLineEdit::textChanged, this, &ForeignTraceDialog::refresh);

    m_radius = new QDoubleSpinBox(this);
    m_radius->setRange(0.001, 10000);
    m_radius->setDecimals(3);
    m_radius->setSuffix(u" mm"_s);
    m_plane = new QComboBox(this);
    m_plane->addItems({u"XY"_s, u"YZ"_s, u"ZX"_s});
    auto* test = new QHBoxLayout;
    test->addWidget(m_radius);
    test->addWidget(new QLabel(tr("plane"), this));
    test->addWidget(m_plane);
    form->addRow(tr("Nominal radius:"), test);

    m_preview = new QTableWidget(this);
    m_preview->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_preview->verticalHeader()->setVisible(false);
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextFormat(Qt::PlainText);
    m_buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_preview, 1);
    layout->addWidget(m_status);
    layout->addWidget(m_buttons);

    m_delimiter->setObjectName(u"delimiter"_s);
    m_decimalComma->setObjectName(u"decimalComma"_s);
    m_skip->setObjectName(u"skipLines"_s);
    m_deviationColumn->setObjectName(u"deviationColumn"_s);
    m_directionColumn->setObjectName(u"directionColumn"_s);
    setMapping(initial);
    for (QComboBox* c : {m_delimiter, m_position, m_unit, m_fileDirection, m_plane})
        connect(c, &QComboBox::currentIndexChanged, this, &ForeignTraceDialog::refresh);
    for (QSpinBox* s : {m_skip, m_positionColumn, m_deviationColumn, m_directionColumn})
        connect(s, &QSpinBox::valueChanged, this, &ForeignTraceDialog::refresh);
    for (QDoubleSpinBox* s : {m_feed, m_startAngle, m_radius})
        connect(s, &QDoubleSpinBox::valueChanged, this, &ForeignTraceDialog::refresh);
    for (QLineEdit* e : {m_ccw, m_cw})
        connect(e, &QLineEdit::textChanged, this, &ForeignTraceDialog::refresh);
    connect(m_decimalComma, &QCheckBox::toggled, this, &ForeignTraceDialog::refresh);
    refresh();
    resize(820, 600);
}

void ForeignTraceDialog::setMapping(const storage::ForeignTraceMapping& m)
{
    const auto* d = std::find(std::begin(kDelimiters), std::end(kDelimiters), m.delimiter);
    m_delimiter->setCurrentIndex(d == std::end(kDelimiters) ? 0 : int(d - std::begin(kDelimiters)));
    m_decimalComma->setChecked(m.decimalComma);
    m_skip->setValue(m.skipLines);
    m_position->setCurrentIndex(m.angleColumn > 0 ? 0 : 1);
    m_positionColumn->setValue(m.angleColumn > 0 ? m.angleColumn : std::max(1, m.timeColumn));
    m_feed->setValue(m.feed.value_or(0));
    m_startAngle->setValue(m.startAngleDeg);
    m_deviationColumn->setValue(m.deviationColumn);
    m_unit->setCurrentIndex(static_cast<int>(m.unit));
    m_directionColumn->setValue(m.directionColumn);
    m_ccw->setText(m.ccwValue);
    m_cw->setText(m.cwValue);
    m_fileDirection->setCurrentIndex(m.fileDirection == model::Direction::Cw ? 1 : 0);
    m_radius->setValue(m.radius);
    m_plane->setCurrentIndex(m.plane == model::TestPlane::YZ ? 1 : m.plane == model::TestPlane::ZX ? 2 : 0);
}

storage::ForeignTraceMapping ForeignTraceDialog::mapping() const
{
    storage::ForeignTraceMapping m;
    m.delimiter = kDelimiters[std::clamp(m_delimiter->currentIndex(), 0, 3)];
    m.decimalComma = m_decimalComma->isChecked();
    m.skipLines = m_skip->value();
    m.angleColumn = m_position->currentIndex() == 0 ? m_positionColumn->value() : 0;
    m.timeColumn = m_position->currentIndex() == 1 ? m_positionColumn->value() : 0;
    m.startAngleDeg = m_startAngle->value();
    if (m_feed->value() > 0)
        m.feed = m_feed->value();
    m.deviationColumn = m_deviationColumn->value();
    m.unit = static_cast<storage::DeviationUnit>(std::clamp(m_unit->currentIndex(), 0, 2));
    m.directionColumn = m_directionColumn->value();
    m.ccwValue = m_ccw->text();
    m.cwValue = m_cw->text();
    m.fileDirection = m_fileDirection->currentIndex() == 1 ? model::Direction::Cw : model::Direction::Ccw;
    m.radius = m_radius->value();
    m.plane = m_plane->currentIndex() == 1 ? model::TestPlane::YZ : m_plane->currentIndex() == 2 ? model::TestPlane::ZX : model::TestPlane::XY;
    return m;
}

QString ForeignTraceDialog::status() const { return m_status->text(); }

QString ForeignTraceDialog::secondFile() const
{
    return m_directionColumn->value() == 0 ? QDir::fromNativeSeparators(m_secondFile->text().trimmed()) : QString();
}

void ForeignTraceDialog::setSecondFile(const QString& path) { m_secondFile->setText(QDir::toNativeSeparators(path)); }

void ForeignTraceDialog::refresh()
{
    const storage::ForeignTraceMapping m = mapping();
    const bool byFile = m.directionColumn == 0;
    m_ccw->setEnabled(!byFile);
    m_cw->setEnabled(!byFile);
    m_fileDirection->setEnabled(byFile);
    m_secondFile->setEnabled(byFile);
    m_browseSecond->setEnabled(byFile);
    const bool byTime = m.timeColumn > 0;
    m_feed->setEnabled(true);
    m_startAngle->setEnabled(byTime);

    const auto rows = storage::previewForeignTrace(m_bytes, m_fileName, m, kPreviewRows);
    int cellColumns = 0;
    for (const auto& r : rows)
        cellColumns = std::max(cellColumns, int(r.cells.size()));
    QStringList headers{tr("Line")};
    for (int c = 1; c <= cellColumns; ++c)
        headers << QString::number(c);
    headers << tr("Angle (°)") << tr("Deviation (µm)") << tr("Direction");
    m_preview->clear();
    m_preview->setColumnCount(int(headers.size()));
    m_preview->setHorizontalHeaderLabels(headers);
    m_preview->setRowCount(int(rows.size()));
    QString firstError;
    for (int i = 0; i < int(rows.size()); ++i) {
        const auto& r = rows[static_cast<std::size_t>(i)];
        m_preview->setItem(i, 0, new QTableWidgetItem(QString::number(r.line)));
        for (int c = 0; c < int(r.cells.size()); ++c)
            m_preview->setItem(i, c + 1, new QTableWidgetItem(r.cells[c]));
        if (r.sample) {
            m_preview->setItem(i, cellColumns + 1, new QTableWidgetItem(QLocale().toString(r.sample->angleDeg, 'f', 4)));
            m_preview->setItem(i, cellColumns + 2, new QTableWidgetItem(QLocale().toString(r.sample->deviationUm, 'f', 4)));
            m_preview->setItem(i, cellColumns + 3,
                               new QTableWidgetItem(r.sample->direction == model::Direction::Cw ? tr("cw") : tr("ccw")));
        } else if (r.error) {
            auto* item = new QTableWidgetItem(r.error->toString());
            item->setForeground(QColor(0xb0, 0x00, 0x20));
            item->setToolTip(r.error->toString());
            m_preview->setItem(i, cellColumns + 1, item);
            m_preview->setSpan(i, cellColumns + 1, 1, 3);
            if (firstError.isEmpty())
                firstError = r.error->toString();
        }
    }
    m_preview->resizeColumnsToContents();
    bool ok = false;
    if (const auto problem = storage::mappingProblem(m))
        m_status->setText(tr("The mapping cannot be used: %1").arg(*problem));
    else if (!firstError.isEmpty())
        m_status->setText(tr("A previewed row does not parse: %1").arg(firstError));
    else if (rows.empty())
        m_status->setText(tr("No rows after the skipped header lines."));
    else if (const QString second = secondFile(); !second.isEmpty() && QFileInfo(second).absoluteFilePath() == QFileInfo(m_fileName).absoluteFilePath())
        m_status->setText(tr("The other direction's file is the file itself."));
    else if (!second.isEmpty() && !QFileInfo(second).isFile())
        m_status->setText(tr("The other direction's file %1 does not exist.").arg(QDir::toNativeSeparators(second)));
    else {
        m_status->setText(tr("The first %n row(s) parse.", nullptr, int(rows.size())));
        ok = true;
    }
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

} // namespace hc::ui
