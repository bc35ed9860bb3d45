#include "storage/ParameterFile.h"

#include "storage/DisplayText.h"

#include "storage/CsvReader.h"
#include "storage/NumberFormat.h"
#include "storage/SessionFile.h"
#include "storage/StrictJson.h"

#include <QJsonDocument>
#include <QJsonParseError>

#include <algorithm>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

/// Error located at the first occurrence of "key" (after `after`, if given, which itself is
/// looked for after `within`: "uncertainty" for the 1σ groups) in the text.
FileError errorAtKey(const QByteArray& bytes, const QString& file, const QString& key, const QString& message,
                     const QString& after = {}, const QString& within = {})
{
    qsizetype from = 0;
    if (!within.isEmpty()) {
        const qsizetype w = bytes.indexOf('"' + within.toUtf8() + '"');
        if (w >= 0)
            from = w;
    }
    if (!after.isEmpty()) {
        const qsizetype a = bytes.indexOf('"' + after.toUtf8() + '"', from);
        if (a >= 0)
            from = a;
    }
    const qsizetype at = bytes.indexOf('"' + key.toUtf8() + '"', from);
    if (at < 0)
        return {file, 0, 0, message};
    const auto [line, column] = textPosition(bytes, at);
    return {file, line, column, message};
}

std::optional<model::ParameterGroup> groupOf(const QString& name)
{
    if (name == u"serial")
        return model::ParameterGroup::Serial;
    if (name == u"centre")
        return model::ParameterGroup::Centre;
    if (name == u"legs")
        return model::ParameterGroup::Legs;
    return std::nullopt;
}

std::expected<model::ErrorParameters, FileError> readGroups(const QJsonObject& object, const QByteArray& bytes,
                                                            const QString& file, const QString& context)
{
    model::ErrorParameters p;
    for (auto it = object.begin(); it != object.end(); ++it) {
        const auto group = groupOf(it.key());
        if (!group)
            return std::unexpected(errorAtKey(bytes, file, it.key(),
                                              u"%1unknown group '%2' (expected serial, centre, legs)"_s.arg(context, displayText(it.key()))));
        if (!it.value().isObject())
            return std::unexpected(errorAtKey(bytes, file, it.key(), u"%1'%2' must be an object of name: value"_s.arg(context, displayText(it.key()))));
        const QJsonObject values = it.value().toObject();
        for (auto v = values.begin(); v != values.end(); ++v) {
            const auto index = model::parameterIndex(v.key().toStdString());
            if (!index || model::parameterCatalogue()[static_cast<std::size_t>(*index)].group != *group)
                return std::unexpected(errorAtKey(bytes, file, v.key(),
                                                  u"%1unknown parameter '%2' in group '%3'"_s.arg(context, displayText(v.key()), it.key()), it.key()));
            if (!v.value().isDouble() || !std::isfinite(v.value().toDouble()))
                return std::unexpected(errorAtKey(bytes, file, v.key(),
                                                  u"%1parameter '%2' must be a finite number"_s.arg(context, v.key()), it.key()));
            // Kinematic errors are small: beyond 1° or 10 mm the file is not in arcsec / µm.
            const auto& info = model::parameterCatalogue()[static_cast<std::size_t>(*index)];
            const bool angle = info.unit == model::ParameterUnit::Arcsec;
            const double limit = model::plausibleLimit(info.unit);
            if (std::abs(v.value().toDouble()) > limit)
                return std::unexpected(errorAtKey(bytes, file, v.key(),
                                                  u"%1parameter '%2' = %3 %4 is beyond ±%5 %4: not a kinematic error in these units"_s.arg(
                                                      context, v.key())
                                                      .arg(v.value().toDouble())
                                                      .arg(angle ? u"arcsec"_s : u"µm"_s)
                                                      .arg(limit),
                                                  it.key()));
            if (context == u"uncertainty: " && v.value().toDouble() < 0)
                return std::unexpected(errorAtKey(bytes, file, v.key(),
                                                  u"%1parameter '%2': a 1σ uncertainty cannot be negative"_s.arg(context, v.key()), it.key(),
                                                  u"uncertainty"_s));
            p.at(*index) = v.value().toDouble();
        }
    }
    return p;
}

void appendGroup(QByteArray& out, const char* name, std::span<const model::ParameterInfo> infos,
                 const model::ErrorParameters& p, int offset, bool last)
{
    out += "    \"";
    out += name;
    out += "\": {";
    for (std::size_t i = 0; i < infos.size(); ++i) {
        out += i == 0 ? "\n" : ",\n";
        out += "      \"" + QByteArray(infos[i].name.data(), static_cast<qsizetype>(infos[i].name.size())) + "\": ";
        out += formatNumber(p.at(offset + static_cast<int>(i)));
    }
    out += last ? "\n    }\n" : "\n    },\n";
}

void appendValues(QByteArray& out, const model::ErrorParameters& p)
{
    appendGroup(out, "serial", model::serialParameters(), p, 0, false);
    appendGroup(out, "centre", model::centreParameters(), p, model::kSerialCount, false);
    appendGroup(out, "legs", model::legParameters(), p, model::kStage1Count, true);
}

} // namespace

std::expected<ParameterFileContent, FileError> parseParameters(const QByteArray& bytes, const QString& file)
{
    if (bytes.trimmed().isEmpty())
        return std::unexpected(FileError{file, 0, 0, u"file is empty"_s});
    // Strict JSON first: QJsonDocument would accept .5 and 1., and keep the last of two keys.
    if (auto strict = checkStrictJson(bytes, file))
        return std::unexpected(*strict);
    QJsonParseError perr;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &perr);
    if (perr.error != QJsonParseError::NoError) {
        const auto [line, column] = textPosition(bytes, perr.offset);
        return std::unexpected(FileError{file, line, column, u"invalid JSON: %1"_s.arg(perr.errorString())});
    }
    if (!doc.isObject())
        return std::unexpected(FileError{file, 1, 1, u"top level must be a JSON object"_s});
    const QJsonObject root = doc.object();
    const QJsonValue format = root.value(u"format");
    if (format.isUndefined())
        return std::unexpected(FileError{file, 1, 1, u"missing \"format\": \"%1\""_s.arg(QLatin1StringView(kParameterFormat))});
    if (format.toString() != QLatin1StringView(kParameterFormat))
        return std::unexpected(errorAtKey(bytes, file, u"format"_s,
                                          u"format must be \"%1\""_s.arg(QLatin1StringView(kParameterFormat))));
    if (root.contains(u"units")) {
        const QJsonValue units = root.value(u"units");
        if (!units.isObject())
            return std::unexpected(errorAtKey(bytes, file, u"units"_s, u"units must be {\"angle\": \"arcsec\", \"length\": \"um\"}"_s));
        const QJsonObject u = units.toObject();
        for (auto it = u.begin(); it != u.end(); ++it) {
            const QString want = it.key() == u"angle" ? u"arcsec"_s : it.key() == u"length" ? u"um"_s : QString();
            if (want.isEmpty())
                return std::unexpected(errorAtKey(bytes, file, it.key(), u"unknown unit kind '%1' (expected angle, length)"_s.arg(displayText(it.key())), u"units"_s));
            if (it.value().toString() != want)
                return std::unexpected(errorAtKey(bytes, file, it.key(),
                                                  u"%1 unit must be \"%2\" (conventions §3), not \"%3\""_s.arg(it.key(), want, displayText(it.value().toVariant().toString())),
                                                  u"units"_s));
        }
    }
    ParameterFileContent content;
    QJsonObject groups;
    for (auto it = root.begin(); it != root.end(); ++it) {
        const QString key = it.key();
        if (key == u"format" || key == u"units")
            continue;
        if (key == u"metadata") {
            if (!it.value().isObject())
                return std::unexpected(errorAtKey(bytes, file, key, u"metadata must be an object"_s));
            content.metadata = it.value().toObject();
        } else if (key == u"uncertainty") {
            if (!it.value().isObject())
                return std::unexpected(errorAtKey(bytes, file, key, u"uncertainty must be an object of groups"_s));
            auto sigma = readGroups(it.value().toObject(), bytes, file, u"uncertainty: "_s);
            if (!sigma)
                return std::unexpected(sigma.error());
            content.uncertainty = *sigma;
        } else if (groupOf(key)) {
            groups.insert(key, it.value());
        } else {
            return std::unexpected(errorAtKey(bytes, file, key, u"unknown key '%1'"_s.arg(displayText(key))));
        }
    }
    auto values = readGroups(groups, bytes, file, QString());
    if (!values)
        return std::unexpected(values.error());
    content.values = *values;
    return content;
}

std::expected<ParameterFileContent, FileError> readParameterFile(const QString& path)
{
    const auto bytes = readWholeFile(path, 16 * 1024 * 1024);
    if (!bytes)
        return std::unexpected(bytes.error());
    return parseParameters(*bytes, path);
}

QByteArray formatParameters(const ParameterFileContent& c)
{
    QByteArray out = "{\n  \"format\": \"";
    out += kParameterFormat;
    out += "\",\n  \"units\": {\"angle\": \"arcsec\", \"length\": \"um\"},\n";
    QByteArray body;
    appendValues(body, c.values);
    // appendValues indents for nesting; the value groups sit at the top level.
    for (const QByteArray& line : body.split('\n'))
        if (!line.isEmpty())
            out += line.mid(2) + '\n';
    if (c.uncertainty) {
        out.chop(1);
        out += ",\n  \"uncertainty\": {\n";
        appendValues(out, *c.uncertainty);
        out += "  }\n";
    }
    if (!c.metadata.isEmpty()) {
        out.chop(1);
        out += ",\n  \"metadata\": ";
        QByteArray meta = QJsonDocument(c.metadata).toJson(QJsonDocument::Indented).trimmed();
        meta.replace("\n", "\n  ");
        out += meta + '\n';
    }
    out += "}\n";
    return out;
}

std::expected<void, FileError> writeParameterFile(const QString& path, const ParameterFileContent& content)
{
    return writeFileAtomically(path, formatParameters(content));
}

} // namespace hc::storage
