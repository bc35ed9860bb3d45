#include "storage/ProfileFile.h"

#include "storage/DisplayText.h"

#include "storage/StrictJson.h"

#include <optional>


#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

using namespace Qt::Literals::StringLiterals;

// Q_INIT_RESOURCE must be used outside a namespace; calling it also keeps the resource's object
// file in the static library's link.
static void initProfileResources()
{
    Q_INIT_RESOURCE(profiles);
}

namespace hc::storage {

namespace {

struct Reader {
    QString file;
    std::optional<FileError> error;

    void fail(const QString& message)
    {
        if (!error)
            error = FileError{file, 0, 0, message};
    }
    void onlyKeys(const QJsonObject& o, const QString& where, const QStringList& keys)
    {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!keys.contains(it.key()))
                fail(u"unknown key '%1'%2 (expected %3)"_s.arg(displayText(it.key()), where, keys.join(u", "_s)));
    }
    double positive(const QJsonObject& o, const QString& key, const QString& where, double max = 1e6)
    {
        const QJsonValue v = o.value(key);
        if (!v.isDouble()) {
            fail(u"'%1'%2 must be a number"_s.arg(key, where));
            return 0;
        }
        const double x = v.toDouble();
        if (!std::isfinite(x) || !(x > 0) || x > max)
            fail(u"'%1'%2 must be a positive number up to %3"_s.arg(key, where).arg(max));
        return x;
    }
    QString text(const QJsonObject& o, const QString& key, bool required)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined() && !required)
            return {};
        if (!v.isString()) {
            fail(u"'%1' must be text"_s.arg(key));
            return {};
        }
        return v.toString();
    }
};

constexpr double kMaxLimit = 1e6;

const QString kBacklash = u"backlash"_s;
const QString kLag = u"lag_ms"_s;

/// The scalar limits of a Tolerances, with their keys.
std::array<std::pair<QString, std::optional<double> model::Tolerances::*>, 4> scalarLimits()
{
    using T = model::Tolerances;
    return {{{u"G_um"_s, &T::G_um}, {u"G_bidirectional_um"_s, &T::G_bidirectional_um}, {u"H_um"_s, &T::H_um}, {u"cyclic_um"_s, &T::cyclicUm}}};
}

QJsonValue axisLimits(const std::array<std::optional<double>, 5>& limits)
{
    QJsonArray a;
    for (const auto& l : limits)
        a.append(l ? QJsonValue(*l) : QJsonValue(QJsonValue::Null));
    return a;
}

bool anySet(const std::array<std::optional<double>, 5>& limits)
{
    return std::any_of(limits.begin(), limits.end(), [](const std::optional<double>& l) { return l.has_value(); });
}

} // namespace

QJsonObject tolerancesJson(const model::Tolerances& t)
{
    QJsonObject o;
    for (const auto& [key, member] : scalarLimits())
        if (const auto& l = t.*member)
            o.insert(key, *l);
    if (anySet(t.backlash))
        o.insert(kBacklash, axisLimits(t.backlash));
    if (anySet(t.lagMs))
        o.insert(kLag, axisLimits(t.lagMs));
    return o;
}

std::expected<model::Tolerances, QString> tolerancesFromJson(const QJsonValue& value)
{
    if (!value.isObject())
        return std::unexpected(u"'tolerances' must be an object"_s);
    const QJsonObject o = value.toObject();
    QStringList keys;
    for (const auto& [key, member] : scalarLimits())
        keys << key;
    keys << kBacklash << kLag;
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!keys.contains(it.key()))
            return std::unexpected(u"unknown key '%1' in tolerances (expected %2)"_s.arg(displayText(it.key()), keys.join(u", "_s)));
    const auto limit = [](const QJsonValue& v, const QString& field) -> std::expected<double, QString> {
        const double x = v.toDouble();
        if (!v.isDouble() || !std::isfinite(x) || !(x > 0) || x > kMaxLimit)
            return std::unexpected(u"%1 in tolerances must be a positive number up to %2"_s.arg(field).arg(kMaxLimit));
        return x;
    };
    model::Tolerances t;
    for (const auto& [key, member] : scalarLimits())
        if (o.contains(key)) {
            const auto x = limit(o.value(key), u"'%1'"_s.arg(key));
            if (!x)
                return std::unexpected(x.error());
            t.*member = *x;
        }
    for (const auto& [key, limits] : {std::pair{kBacklash, &t.backlash}, std::pair{kLag, &t.lagMs}}) {
        if (!o.contains(key))
            continue;
        const QJsonValue v = o.value(key);
        if (!v.isArray() || v.toArray().size() != 5)
            return std::unexpected(u"'%1' in tolerances must be a list of five limits (d1 d2 d3 θ4 θ5), null for no limit"_s.arg(key));
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < 5; ++i) {
            if (a.at(i).isNull())
                continue;
            const auto x = limit(a.at(i), u"'%1' entry %2"_s.arg(key).arg(i + 1));
            if (!x)
                return std::unexpected(x.error());
            (*limits)[static_cast<std::size_t>(i)] = *x;
        }
    }
    if (const std::string why = t.validate(); !why.empty())
        return std::unexpected(QString::fromStdString(why));
    return t;
}

QString ProgramSettings::problem() const
{
    if (axisLetters.size() != 5)
        return u"the axis letters must be five letters, for d1 d2 d3 θ4 θ5 (got '%1')"_s.arg(displayText(axisLetters.left(20)));
    if (const std::string why = letters().problem(); !why.empty())
        return QString::fromStdString(why);
    if (const std::string why = model::captureCodeProblem(captureCode.toStdString()); !why.empty())
        return QString::fromStdString(why);
    if (!(dwellSeconds >= 0 && dwellSeconds <= 3600))
        return u"the dwell must be in [0, 3600] s (got %1)"_s.arg(dwellSeconds);
    if (!(feedMmPerMin > 0 && feedMmPerMin <= 1e5))
        return u"the feed must be in (0, 100000] mm/min (got %1)"_s.arg(feedMmPerMin);
    return {};
}

model::AxisLetters ProgramSettings::letters() const
{
    model::AxisLetters l;
    for (qsizetype i = 0; i < 5; ++i)
        l.letters[static_cast<std::size_t>(i)] = i < axisLetters.size() && axisLetters[i].unicode() < 128 ? axisLetters[i].toLatin1() : '?';
    return l;
}

std::expected<MachineProfile, FileError> parseProfile(const QByteArray& bytes, const QString& fileName)
{
    if (auto strict = checkStrictJson(bytes, fileName))
        return std::unexpected(*strict);
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return std::unexpected(FileError{fileName, 0, 0, u"not valid JSON: %1 at byte %2"_s.arg(parseError.errorString()).arg(parseError.offset)});
    if (!doc.isObject())
        return std::unexpected(FileError{fileName, 0, 0, u"a profile file holds one JSON object"_s});
    const QJsonObject root = doc.object();
    Reader r{fileName, {}};
    if (root.value(u"format"_s).toString() != QLatin1String(kProfileFormat))
        return std::unexpected(FileError{fileName, 0, 0, u"not a profile file: 'format' must be \"%1\""_s.arg(QLatin1String(kProfileFormat))});
    r.onlyKeys(root, {}, {u"format"_s, u"name"_s, u"geometry_mm"_s, u"wrist_limit_deg"_s, u"ballbar"_s, u"program"_s,
                             u"screw_pitch_mm"_s, u"tolerances"_s, u"notes"_s});

    MachineProfile p;
    p.name = r.text(root, u"name"_s, true).trimmed();
    if (!r.error && p.name.isEmpty())
        r.fail(u"'name' must not be empty"_s);
    const QJsonObject g = root.value(u"geometry_mm"_s).toObject();
    if (!root.value(u"geometry_mm"_s).isObject())
        r.fail(u"'geometry_mm' must be an object"_s);
    const QString inGeometry = u" in geometry_mm"_s;
    r.onlyKeys(g, inGeometry, {u"ra"_s, u"rb"_s, u"L0"_s, u"L1"_s, u"L2"_s, u"d0"_s, u"stroke"_s});
    p.geometry.ra = r.positive(g, u"ra"_s, inGeometry);
    p.geometry.rb = r.positive(g, u"rb"_s, inGeometry);
    p.geometry.L0 = r.positive(g, u"L0"_s, inGeometry);
    p.geometry.L1 = r.positive(g, u"L1"_s, inGeometry);
    p.geometry.L2 = r.positive(g, u"L2"_s, inGeometry);
    p.geometry.d0 = r.positive(g, u"d0"_s, inGeometry);
    p.geometry.stroke = r.positive(g, u"stroke"_s, inGeometry);
    p.geometry.wristLimitDeg = r.positive(root, u"wrist_limit_deg"_s, {}, 180);

    const QJsonObject b = root.value(u"ballbar"_s).toObject();
    if (!root.value(u"ballbar"_s).isObject())
        r.fail(u"'ballbar' must be an object"_s);
    const QString inBallbar = u" in ballbar"_s;
    r.onlyKeys(b, inBallbar, {u"model"_s, u"accuracy_um"_s, u"nominal_lengths_mm"_s});
    p.ballbar.model = r.text(b, u"model"_s, true);
    p.ballbar.accuracyUm = r.positive(b, u"accuracy_um"_s, inBallbar, 1000);
    p.ballbar.nominalLengthsMm.clear();
    const QJsonValue lengths = b.value(u"nominal_lengths_mm"_s);
    if (!lengths.isArray() || lengths.toArray().isEmpty())
        r.fail(u"'nominal_lengths_mm' in ballbar must be a list of at least one length"_s);
    for (const QJsonValue& v : lengths.toArray()) {
        const double x = v.toDouble(-1);
        if (!v.isDouble() || !std::isfinite(x) || !(x > 0) || x > 10000)
            r.fail(u"'nominal_lengths_mm' in ballbar must hold positive lengths in mm"_s);
        p.ballbar.nominalLengthsMm.append(x);
    }
    // The measurement-program fields (optional: files written before them get the defaults).
    if (root.contains(u"program"_s)) {
        const QJsonObject prog = root.value(u"program"_s).toObject();
        if (!root.value(u"program"_s).isObject())
            r.fail(u"'program' must be an object"_s);
        const QString inProgram = u" in program"_s;
        r.onlyKeys(prog, inProgram, {u"axis_letters"_s, u"capture_code"_s, u"dwell_s"_s, u"feed_mm_per_min"_s});
        if (prog.contains(u"axis_letters"_s))
            p.program.axisLetters = r.text(prog, u"axis_letters"_s, true);
        if (prog.contains(u"capture_code"_s))
            p.program.captureCode = r.text(prog, u"capture_code"_s, true);
        if (prog.contains(u"dwell_s"_s)) {
            const QJsonValue v = prog.value(u"dwell_s"_s);
            if (!v.isDouble())
                r.fail(u"'dwell_s' in program must be a number"_s);
            p.program.dwellSeconds = v.toDouble();
        }
        if (prog.contains(u"feed_mm_per_min"_s))
            p.program.feedMmPerMin = r.positive(prog, u"feed_mm_per_min"_s, inProgram, 1e5);
        if (const QString why = p.program.problem(); !why.isEmpty())
            r.fail(u"'program': %1"_s.arg(why));
    }
    // The screw pitch and the limits (optional: older files keep the default pitch and no limit).
    if (root.contains(u"screw_pitch_mm"_s))
        p.screwPitchMm = r.positive(root, u"screw_pitch_mm"_s, {}, kMaxScrewPitchMm);
    if (root.contains(u"tolerances"_s)) {
        if (auto t = tolerancesFromJson(root.value(u"tolerances"_s)))
            p.tolerances = *t;
        else
            r.fail(t.error());
    }
    p.notes = r.text(root, u"notes"_s, false);
    if (r.error)
        return std::unexpected(*r.error);
    return p;
}

std::expected<MachineProfile, FileError> readProfileFile(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::unexpected(FileError{path, 0, 0, u"cannot read: %1"_s.arg(file.errorString())});
    constexpr qint64 kMaxBytes = 1 << 20;
    const QByteArray bytes = file.read(kMaxBytes + 1);
    if (bytes.size() > kMaxBytes)
        return std::unexpected(FileError{path, 0, 0, u"larger than 1 MiB: not a profile file"_s});
    return parseProfile(bytes, path);
}

QByteArray formatProfile(const MachineProfile& p)
{
    QJsonArray lengths;
    for (double x : p.ballbar.nominalLengthsMm)
        lengths.append(x);
    const model::MachineGeometry& g = p.geometry;
    const QJsonObject root{
        {u"format"_s, QLatin1String(kProfileFormat)},
        {u"name"_s, p.name},
        {u"geometry_mm"_s, QJsonObject{{u"ra"_s, g.ra}, {u"rb"_s, g.rb}, {u"L0"_s, g.L0}, {u"L1"_s, g.L1},
                                       {u"L2"_s, g.L2}, {u"d0"_s, g.d0}, {u"stroke"_s, g.stroke}}},
        {u"wrist_limit_deg"_s, g.wristLimitDeg},
        {u"ballbar"_s, QJsonObject{{u"model"_s, p.ballbar.model}, {u"accuracy_um"_s, p.ballbar.accuracyUm},
                                   {u"nominal_lengths_mm"_s, lengths}}},
        {u"program"_s, QJsonObject{{u"axis_letters"_s, p.program.axisLetters}, {u"capture_code"_s, p.program.captureCode},
                                   {u"dwell_s"_s, p.program.dwellSeconds}, {u"feed_mm_per_min"_s, p.program.feedMmPerMin}}},
        {u"screw_pitch_mm"_s, p.screwPitchMm},
        {u"tolerances"_s, tolerancesJson(p.tolerances)},
        {u"notes"_s, p.notes},
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::expected<MachineProfile, FileError> defaultMachineProfile()
{
    initProfileResources();
    return readProfileFile(u":/profiles/paper-prototype.json"_s);
}

} // namespace hc::storage
