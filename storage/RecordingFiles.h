#pragma once

// The two recordings of a measurement run (machine-io §3), read strictly and as a stream: the
// machine log (the controller's axis trace) and the ball-bar log. A one-hour run at 1 kHz is
// 3.6 M rows; the readers hold one line at a time (LineReader), never the file.

#include "model/Recording.h"
#include "storage/FileError.h"
#include "storage/LineReader.h"

#include <QByteArray>
#include <QString>

#include <expected>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hc::storage {

class StagedFiles;

/// Columns of a machine log (time first, then model::MachineSample::readings in order).
const std::vector<std::string_view>& machineLogColumns();
/// Columns of a ball-bar log.
const std::vector<std::string_view>& ballbarLogColumns();

/// Reads one recording row by row. open() reads the comments, the metadata and the header row
/// (columns in any order; missing, unknown or repeated ones refused); next() gives the rows.
/// Refused with file:line:column: a malformed or non-finite cell, a wrong cell count, a time
/// not strictly after the previous row's, a title line naming the other kind of recording, a
/// malformed or repeated known metadata key, no data rows. Unknown metadata keys are notes.
class RecordingReader {
public:
    RecordingReader(const RecordingReader&) = delete;
    RecordingReader& operator=(const RecordingReader&) = delete;
    virtual ~RecordingReader();

    std::expected<void, FileError> open();
    const QString& fileName() const { return m_path; }
    const std::vector<std::pair<std::string, std::string>>& notes() const { return m_notes; }
    /// Bytes read so far and the file's size (progress).
    qint64 position() const { return m_lines ? m_lines->position() : 0; }
    qint64 size() const { return m_lines ? m_lines->size() : 0; }
    /// Data rows returned so far.
    qint64 rows() const { return m_rows; }
    /// 1-based number of the line last read (the row last returned).
    int lineNumber() const;

protected:
    RecordingReader(const QString& path, const std::vector<std::string_view>& columns, std::string_view title,
                    std::string_view otherTitle);
    /// The next row's cells as numbers in the order of the columns; false at the end.
    std::expected<bool, FileError> nextValues(double* values);
    /// A known metadata key (value trimmed): an error to refuse it, or nothing when taken.
    virtual std::expected<bool, FileError> takeMetadata(std::string_view key, std::string_view value, int line);
    virtual std::expected<void, FileError> checkHeader() { return {}; }

private:
    std::expected<bool, FileError> nextLine(std::string_view& line, bool& comment);

    QString m_path;
    std::unique_ptr<LineReader> m_lines; ///< opened by open(), once the path is known to be a regular file
    std::vector<std::string_view> m_columns;
    std::string_view m_title, m_otherTitle;
    std::vector<std::pair<std::string, std::string>> m_notes;
    std::vector<int> m_mapping; ///< header position → column index
    std::vector<std::string_view> m_cells;
    std::vector<int> m_starts;
    bool m_opened = false;
    bool m_titleChecked = false;
    qint64 m_rows = 0;
    double m_lastTime = 0;
    int m_lastTimeLine = 0;
};

/// `# hybridcal machine log`, `time_s,theta1_deg,…,d3_mm`.
class MachineLogReader final : public RecordingReader {
public:
    explicit MachineLogReader(const QString& path);
    std::expected<bool, FileError> next(model::MachineSample& sample);
};

/// `# hybridcal ballbar log`, `# ballbar_calibrated_mm: L` (required), `time_s,deviation_um`.
class BallbarLogReader final : public RecordingReader {
public:
    explicit BallbarLogReader(const QString& path);
    std::expected<bool, FileError> next(model::BallbarSample& sample);
    /// The calibrated bar length (mm), known after open().
    double calibratedLengthMm() const { return m_calibrated; }
    /// The line of `# ballbar_calibrated_mm`.
    int calibratedLine() const { return m_calibratedLine; }

protected:
    std::expected<bool, FileError> takeMetadata(std::string_view key, std::string_view value, int line) override;
    std::expected<void, FileError> checkHeader() override;

private:
    double m_calibrated = 0;
    int m_calibratedLine = 0;
};

/// Streams a recording to a file atomically (AtomicStreamWriter): nothing replaces the target
/// until commit(). Numbers with 12 significant digits (conventions §4), times with 12 too.
class RecordingWriter final {
public:
    /// `staged`: saved with others all or nothing, by stageInto() and StagedFiles::commit()
    /// instead of commit().
    explicit RecordingWriter(const QString& path, bool staged = false);
    ~RecordingWriter();
    /// Title, metadata (`# key: value`) and the header row.
    std::expected<void, FileError> openMachineLog(const std::vector<std::pair<std::string, std::string>>& metadata = {});
    std::expected<void, FileError> openBallbarLog(double calibratedLengthMm,
                                                  const std::vector<std::pair<std::string, std::string>>& metadata = {});
    std::expected<void, FileError> write(const model::MachineSample& sample);
    std::expected<void, FileError> write(const model::BallbarSample& sample);
    std::expected<void, FileError> commit();
    /// A staged writer: complete and synced, handed to `files` (AtomicStreamWriter::stageInto).
    std::expected<void, FileError> stageInto(StagedFiles& files);
    qint64 rowsWritten() const { return m_rows; }

private:
    std::expected<void, FileError> open(QByteArray head);
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    qint64 m_rows = 0;
};

} // namespace hc::storage
