#include "storage/Importers.h"

#include "storage/CsvReader.h"
#include "storage/Database.h"
#include "storage/DisplayText.h"
#include "storage/Schema.h"
#include "storage/SessionFile.h"
#include "storage/SessionRepository.h"
#include "storage/Sha256.h"
#include "storage/TraceFile.h"

#include <QDate>
#include <QDateTime>
#include <QRegularExpression>
#include <QTime>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <cmath>


using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

/// The parser's limits for an import: checked while parsing, so that an error names the
/// first row too many.
CsvLimits csvLimits(const ImportLimits& limits, std::size_t maxRows)
{
    CsvLimits l;
    l.maxBytes = limits.maxBytes;
    l.maxRows = maxRows;
    return l;
}

} // namespace

QString sha256Hex(const QByteArray& bytes)
{
    Sha256 hash;
    hash.add(bytes);
    return hash.hex();
}

StorageError fileRefused(const FileError& error)
{
    return {StorageError::Code::InvalidInput, error.toString() + u" (nothing was stored)"_s, error};
}

std::expected<SessionRecord, FileError> sessionFromBytes(const QByteArray& bytes, const QString& fileName, const ImportLimits& limits)
{
    auto parsed = parseSession(bytes, fileName, csvLimits(limits, limits.maxMeasurements));
    if (!parsed)
        return std::unexpected(parsed.error());
    SessionRecord s;
    s.centre = parsed->centre;
    s.barLengthMm = parsed->nominalLength;
    s.clockOffsetSeconds = parsed->clockOffsetSeconds;
    s.planning.plan = u"imported"_s;
    s.planning.points = static_cast<int>(parsed->measurements.size());
    s.source.kind = SessionSource::Kind::Imported;
    s.source.fileName = QFileInfo(fileName).fileName();
    s.source.sha256 = sha256Hex(bytes);
    s.rows.reserve(static_cast<qsizetype>(parsed->measurements.size()));
    for (const model::Measurement& m : parsed->measurements)
        s.rows.append(MeasurementRow{m, false, QString()});
    // A session assembled from the machine's recordings (`hybridcal assemble`: its notes name the
    // logs and their SHA-256) is stored as measured on the machine, with the recordings' checksum.
    QString machineLog, recordingsSha;
    QStringList ballbarLogs;
    bool assembled = false;
    for (const auto& [key, value] : parsed->notes) {
        const QString v = QString::fromStdString(value).trimmed();
        if (key == "source" && v == u"assembled from recordings")
            assembled = true;
        else if (key == "machine_log")
            machineLog = v;
        else if (key == "ballbar_log")
            ballbarLogs << v;
        else if (key == "recordings_sha256" && v.size() == 64
                 && std::all_of(v.begin(), v.end(), [](QChar c) { return c.isDigit() || (c >= u'a' && c <= u'f'); }))
            recordingsSha = v;
    }
    if (assembled && !machineLog.isEmpty() && !ballbarLogs.isEmpty() && !recordingsSha.isEmpty()) {
        s.source.kind = SessionSource::Kind::Machine;
        s.source.fileName = (QStringList{machineLog} + ballbarLogs).join(u" + "_s);
        s.source.sha256 = recordingsSha;
    }
    for (const auto& [key, value] : parsed->notes) {
        s.notes.append({QString::fromStdString(key), QString::fromStdString(value)});
        if (key == "operator" && s.operatorName.isEmpty())
            s.operatorName = QString::fromStdString(value);
        // The air temperature the operator wrote down, as a trace file gives it (`# temperature_c:`);
        // kept as a note too, so that an export gives the file back.
        if (key == "temperature_c" && !s.temperatureC) {
            bool ok = false;
            const double t = QString::fromStdString(value).trimmed().toDouble(&ok);
            if (ok && std::isfinite(t))
                s.temperatureC = t;
        }
    }
    return s;
}

std::expected<SessionRecord, FileError> readSessionForImport(const QString& path, const ImportLimits& limits)
{
    // One reader and one set of limits for every file: size, emptiness and rows are checked by
    // readWholeFile and parseCsv.
    auto bytes = readWholeFile(path, limits.maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    return sessionFromBytes(*bytes, path, limits);
}

std::expected<std::optional<QDateTime>, FileError> recordedDate(const std::vector<std::pair<std::string, std::string>>& notes,
                                                               const QString& fileName)
{
    for (const auto& [key, value] : notes) {
        if (key != "date")
            continue;
        const QString text = QString::fromStdString(value).trimmed();
        // ISO 8601: a date, or a date and time with an optional zone (none: the local time).
        QDateTime t;
        static const QRegularExpression shape(u"^\\d{4}-\\d{2}-\\d{2}([T ]\\d{2}:\\d{2}(:\\d{2}(\\.\\d{1,3})?)?(Z|[+-]\\d{2}:?\\d{2})?)?$"_s);
        if (shape.match(text).hasMatch()) {
            QString iso = text;
            iso.replace(u' ', u'T');
            t = iso.size() == 10 ? QDateTime(QDate::fromString(iso, Qt::ISODate), QTime(0, 0)) : QDateTime::fromString(iso, Qt::ISODateWithMs);
        }
        if (!t.isValid())
            return std::unexpected(FileError{fileName, 0, 0,
                                             u"the date '%1' (# date:) is not an ISO 8601 date or time, e.g. 2026-12-16 or 2026-12-16T14:30:00+01:00"_s.arg(
                                                 displayText(QStringView(text)))});
        return t.toUTC();
    }
    return std::nullopt;
}

std::expected<CircularTestRecord, FileError> traceFromBytes(const QByteArray& bytes, const QString& fileName, const ImportLimits& limits)
{
    auto parsed = parseTrace(bytes, fileName, csvLimits(limits, limits.maxTraceSamples));
    if (!parsed)
        return std::unexpected(parsed.error());
    CircularTestRecord t;
    t.trace = std::move(*parsed);
    t.label = QFileInfo(fileName).fileName();
    t.mode = u"measured"_s;
    t.sourceFileName = QFileInfo(fileName).fileName();
    t.sha256 = sha256Hex(bytes);
    t.sampleCount = static_cast<int>(t.trace.samples.size());
    for (const auto& [key, value] : t.trace.notes)
        if (key == "instrument")
            t.instrument = QString::fromStdString(value);
    // The date of the test (storage/DateText.h): the one recorded in the file, else now.
    auto recorded = recordedDate(t.trace.notes, fileName);
    if (!recorded)
        return std::unexpected(recorded.error());
    t.created = recorded->value_or(QDateTime::currentDateTimeUtc());
    return t;
}

std::expected<CircularTestRecord, FileError> readTraceForImport(const QString& path, const ImportLimits& limits)
{
    auto bytes = readWholeFile(path, limits.maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    return traceFromBytes(*bytes, path, limits);
}

std::expected<CircularTestRecord, FileError> readForeignTraceForImport(const QString& path, const ForeignTraceMapping& mapping,
                                                                       const QString& secondPath)
{
    auto bytes = readWholeFile(path, kTraceFileLimits.maxBytes);
    if (!bytes)
        return std::unexpected(bytes.error());
    auto trace = parseForeignTrace(*bytes, path, mapping);
    if (!trace)
        return std::unexpected(trace.error());
    Sha256 hash;
    hash.add(*bytes);
    QString source = QFileInfo(path).fileName();
    if (!secondPath.isEmpty()) {
        if (mapping.directionColumn > 0)
            return std::unexpected(FileError{secondPath, 0, 0, u"a second file is the other direction: map no direction column"_s});
        auto second = readWholeFile(secondPath, kTraceFileLimits.maxBytes);
        if (!second)
            return std::unexpected(second.error());
        ForeignTraceMapping other = mapping;
        other.fileDirection = mapping.fileDirection == model::Direction::Ccw ? model::Direction::Cw : model::Direction::Ccw;
        const auto otherTrace = parseForeignTrace(*second, secondPath, other);
        if (!otherTrace)
            return std::unexpected(otherTrace.error());
        if (auto joined = appendDirection(*trace, *otherTrace, secondPath); !joined)
            return std::unexpected(joined.error());
        hash.add(*second);
        source += u" + "_s + QFileInfo(secondPath).fileName();
    }
    CircularTestRecord t;
    t.trace = std::move(*trace);
    t.label = QFileInfo(path).fileName();
    t.mode = u"measured"_s;
    t.sourceFileName = source;
    t.sha256 = hash.hex();
    t.sampleCount = static_cast<int>(t.trace.samples.size());
    t.created = QDateTime::currentDateTimeUtc(); // a foreign file records no date we read
    return t;
}

model::MeasurementSession toMeasurementSession(const SessionRecord& s)
{
    model::MeasurementSession m;
    m.centre = s.centre;
    m.nominalLength = s.barLengthMm;
    m.clockOffsetSeconds = s.clockOffsetSeconds;
    m.measurements.reserve(static_cast<std::size_t>(s.rows.size()));
    for (const MeasurementRow& r : s.rows)
        m.measurements.push_back(r.measurement);
    // The operator goes back as `# operator:` metadata, which is where an import reads it from:
    // the first operator note says who the stored operator is (--operator may have replaced the
    // file's), or one is added before the other notes.
    bool operatorWritten = s.operatorName.isEmpty();
    if (!operatorWritten && std::none_of(s.notes.begin(), s.notes.end(), [](const auto& n) { return n.first == u"operator"_s; })) {
        m.notes.emplace_back("operator", s.operatorName.toStdString());
        operatorWritten = true;
    }
    for (const auto& [key, value] : s.notes) {
        if (key == u"operator"_s && !operatorWritten) {
            m.notes.emplace_back("operator", s.operatorName.toStdString());
            operatorWritten = true;
            continue;
        }
        m.notes.emplace_back(key.toStdString(), value.toStdString());
    }
    return m;
}

std::expected<SessionImport, StorageError> importSessionFile(Database& db, const QString& path, qint64 profileId,
                                                             const QString& operatorName, const ImportLimits& limits)
{
    auto record = readSessionForImport(path, limits);
    if (!record)
        return std::unexpected(fileRefused(record.error()));
    return storeSession(db, std::move(*record), profileId, operatorName);
}

std::expected<SessionImport, StorageError> storeSession(Database& db, SessionRecord record, qint64 profileId, const QString& operatorName)
{
    record.profileId = profileId;
    if (!operatorName.isEmpty())
        record.operatorName = operatorName;
    auto id = SessionRepository(db).add(record);
    if (!id)
        return std::unexpected(id.error());
    return SessionImport{*id, static_cast<int>(record.rows.size())};
}

std::expected<int, StorageError> exportSessionFile(Database& db, qint64 sessionId, const QString& path)
{
    auto session = SessionRepository(db).get(sessionId);
    if (!session)
        return std::unexpected(session.error());
    if (auto written = writeSessionFile(path, toMeasurementSession(*session)); !written)
        return std::unexpected(StorageError{StorageError::Code::CannotOpen, written.error().toString(), written.error()});
    return static_cast<int>(session->rows.size());
}

std::expected<void, StorageError> checkImportProfile(const QString& location, const QString& profileName)
{
    const QString builtIn = QString::fromUtf16(kPaperPrototypeName);
    if (profileName == builtIn)
        return {};
    const auto holds = Database::holdsData(location);
    if (!holds)
        return std::unexpected(holds.error());
    if (*holds)
        return {}; // the database says, once open, whether it holds the profile
    // One line, and not a whole pasted file: control characters out, long names cut.
    const QString shown = displayText(QStringView(profileName));
    return std::unexpected(StorageError{StorageError::Code::NotFound,
                                        u"there is no machine profile named '%1': a new database holds only '%2' (nothing was created at %3)"_s.arg(
                                            shown, builtIn, Database::displayLocation(location))});
}

} // namespace hc::storage
