#include "storage/SqlValues.h"

#include "storage/DateText.h"

#include "storage/NumberFormat.h"

#include <QStringList>
#include <QtEndian>

#include <cmath>
#include <cstring>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage::sql {

QVariant text(const QString& s) { return s.isNull() ? QVariant(u""_s) : QVariant(s); }
QVariant text(const std::string& s) { return text(QString::fromStdString(s)); }

QVariant optionalNumber(const std::optional<double>& v) { return v ? QVariant(*v) : QVariant(QMetaType::fromType<double>()); }
std::optional<double> optionalNumber(const QVariant& v)
{
    if (v.isNull())
        return std::nullopt;
    return v.toDouble();
}

QVariant optionalId(const std::optional<qint64>& v) { return v ? QVariant(*v) : QVariant(QMetaType::fromType<qlonglong>()); }
std::optional<qint64> optionalId(const QVariant& v)
{
    if (v.isNull())
        return std::nullopt;
    return v.toLongLong();
}

QString timestamp(const QDateTime& t)
{
    return isoTime(t.isValid() ? t : QDateTime::currentDateTimeUtc());
}

QDateTime timestamp(const QVariant& v)
{
    // The stored text ends in 'Z', so the parsed time is already UTC.
    return QDateTime::fromString(v.toString(), Qt::ISODateWithMs).toUTC();
}

QString now() { return timestamp(QDateTime::currentDateTimeUtc()); }

QString numberList(const QList<double>& values)
{
    QByteArray out;
    for (qsizetype i = 0; i < values.size(); ++i) {
        if (i > 0)
            out += ',';
        out += formatNumber(values[i]);
    }
    return QString::fromLatin1(out);
}

std::expected<QList<double>, QString> numberList(const QString& text)
{
    QList<double> values;
    if (text.isEmpty())
        return values;
    const QStringList cells = text.split(u',');
    for (qsizetype i = 0; i < cells.size(); ++i) {
        const QByteArray cell = cells[i].toUtf8();
        const auto v = parseNumber(std::string_view(cell.constData(), static_cast<std::size_t>(cell.size())));
        if (!v)
            return std::unexpected(u"number %1 of %2 ('%3') is not a finite number"_s.arg(i + 1).arg(cells.size()).arg(cells[i].left(40)));
        values.append(*v);
    }
    return values;
}

QString parameters(const model::ErrorParameters& p)
{
    QList<double> values;
    values.reserve(model::kParameterCount);
    for (int i = 0; i < model::kParameterCount; ++i)
        values.append(p.at(i));
    return numberList(values);
}

std::expected<model::ErrorParameters, QString> parameters(const QString& text)
{
    const auto values = numberList(text);
    if (!values)
        return std::unexpected(values.error());
    if (values->size() != model::kParameterCount)
        return std::unexpected(u"%1 numbers instead of %2"_s.arg(values->size()).arg(model::kParameterCount));
    model::ErrorParameters p;
    for (int i = 0; i < model::kParameterCount; ++i)
        p.at(i) = (*values)[i];
    return p;
}

std::optional<QString> firstNonFinite(const model::ErrorParameters& p)
{
    for (int i = 0; i < model::kParameterCount; ++i)
        if (!std::isfinite(p.at(i)))
        {
            const std::string_view name = model::parameterCatalogue()[static_cast<std::size_t>(i)].name;
            return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
        }
    return std::nullopt;
}

QString notes(const std::vector<std::pair<std::string, std::string>>& notes)
{
    QString out;
    for (const auto& [key, value] : notes)
        out += QString::fromStdString(key) + u": "_s + QString::fromStdString(value) + u'\n';
    return out;
}

std::vector<std::pair<std::string, std::string>> notes(const QString& text)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const QString& line : text.split(u'\n', Qt::SkipEmptyParts)) {
        const qsizetype colon = line.indexOf(u": "_s);
        if (colon < 0)
            out.emplace_back(line.toStdString(), std::string());
        else
            out.emplace_back(line.left(colon).toStdString(), line.mid(colon + 2).toStdString());
    }
    return out;
}

namespace {
constexpr qsizetype kSampleBytes = 17;
constexpr char kSampleMagic[4] = {'H', 'C', 'S', '1'};
} // namespace

QByteArray samples(const std::vector<model::CircularTrace::Sample>& samples)
{
    QByteArray blob(8 + static_cast<qsizetype>(samples.size()) * kSampleBytes, Qt::Uninitialized);
    char* p = blob.data();
    std::memcpy(p, kSampleMagic, 4);
    qToLittleEndian(static_cast<quint32>(samples.size()), p + 4);
    p += 8;
    for (const auto& s : samples) {
        qToLittleEndian(s.angleDeg, p);
        qToLittleEndian(s.deviationUm, p + 8);
        p[16] = s.direction == model::Direction::Cw ? 1 : 0;
        p += kSampleBytes;
    }
    return blob;
}

std::optional<std::vector<model::CircularTrace::Sample>> samples(const QByteArray& blob)
{
    if (blob.size() < 8 || std::memcmp(blob.constData(), kSampleMagic, 4) != 0)
        return std::nullopt;
    const char* p = blob.constData();
    const quint32 count = qFromLittleEndian<quint32>(p + 4);
    if (blob.size() != 8 + static_cast<qsizetype>(count) * kSampleBytes)
        return std::nullopt;
    std::vector<model::CircularTrace::Sample> out(count);
    p += 8;
    for (auto& s : out) {
        s.angleDeg = qFromLittleEndian<double>(p);
        s.deviationUm = qFromLittleEndian<double>(p + 8);
        s.direction = p[16] ? model::Direction::Cw : model::Direction::Ccw;
        p += kSampleBytes;
    }
    return out;
}

} // namespace hc::storage::sql
