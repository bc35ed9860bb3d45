#include "ui/wizard/WizardSupport.h"

#include "ui/ParameterText.h"
#include "core/TraceImport.h"

#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLocale>
#include <QStandardPaths>
#include <QStringList>

#include <cmath>
#include <utility>

using namespace Qt::Literals::StringLiterals;

namespace hc::ui {

QDoubleSpinBox* doubleSpinBox(QWidget* parent, double min, double max, double value, int decimals, const QString& suffix,
                              const QString& name)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setValue(value);
    box->setSuffix(suffix);
    box->setObjectName(name);
    return box;
}

QString formatNumber(double value, int decimals) { return QLocale().toString(value, 'f', decimals); }

QString fromUtf8View(std::string_view text) { return QString::fromUtf8(text.data(), qsizetype(text.size())); }

const model::ParameterInfo* parameterInfo(const std::string& name)
{
    const auto index = model::parameterIndex(name);
    return index ? &model::parameterCatalogue()[*index] : nullptr;
}

QString explainCombination(const std::vector<solver::WeightedName>& combination)
{
    if (combination.empty())
        return {};
    QStringList terms, meanings;
    for (std::size_t i = 0; i < combination.size() && i < 4; ++i) {
        const auto& w = combination[i];
        const QString magnitude = formatNumber(std::abs(w.weight), 2);
        const QString name = QString::fromStdString(w.name);
        if (i == 0)
            terms << (w.weight < 0 ? u"−%1 %2"_s : u"%1 %2"_s).arg(magnitude, name);
        else
            terms << (w.weight < 0 ? u"− %1 %2"_s : u"+ %1 %2"_s).arg(magnitude, name);
        if (const auto* info = parameterInfo(w.name))
            meanings << u"%1 (%2)"_s.arg(parameterMeaning(*info), name);
        else
            meanings << name;
    }
    const QString list = meanings.size() > 1
                             ? WizardText::tr("%1 and %2").arg(meanings.mid(0, meanings.size() - 1).join(u", "_s), meanings.last())
                             : meanings.first();
    return WizardText::tr("The ball-bar readings cannot tell %1 apart: moving them together as %2 changes no measured length. "
                          "This combination is left at zero (minimum-norm solution); measure with another centre to determine it.")
        .arg(list, terms.join(u' '));
}

QString defaultOutputFolder()
{
    QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (docs.isEmpty())
        docs = QDir::homePath();
    return QDir(docs).filePath(u"HybridCal"_s);
}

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

QString virtualBallbarName()
{
    return WizardText::tr("virtual ball-bar");
}

storage::CircularTestRecord virtualBallbarTest(const solver::CircleSimulation& simulation, const QString& label)
{
    storage::CircularTestRecord record;
    record.label = label;
    record.created = QDateTime::currentDateTimeUtc();
    record.mode = u"actuators"_s;
    record.instrument = virtualBallbarName();
    record.trace = simulation.trace;
    record.figures = core::circularFigures(simulation.analysis);
    return record;
}

} // namespace hc::ui
