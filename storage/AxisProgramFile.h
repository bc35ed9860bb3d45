#pragma once

// Axis programs (machine-io §1): the ISO 6983 subset the controller runs, written as a stream
// and read back strictly, block by block, in constant memory.

#include "model/AxisProgram.h"
#include "storage/AtomicFile.h"
#include "storage/FileError.h"

#include <QByteArray>
#include <QString>

#include <expected>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace hc::storage {

/// The first line and the `(key: value)` metadata comments of a program.
struct AxisProgramHeader {
    std::string kind; ///< "measurement", "compensated", …: the first line is "(hybridcal <kind> program)"
    std::vector<std::pair<std::string, std::string>> metadata;
};

/// One block as text (without a line break): motion blocks carry all five axis words with six
/// decimals, G01 its inverse-time F; comments have '(' and ')' replaced so they stay one comment.
QByteArray formatAxisBlock(const model::AxisBlock& block, const model::AxisLetters& letters);
/// The same appended to `line` (the writer's reused buffer).
void appendAxisBlock(QByteArray& line, const model::AxisBlock& block, const model::AxisLetters& letters);

/// The first line, the metadata comments and the modes line "G90 G21 G93" of a program.
QByteArray formatAxisProgramHeader(const AxisProgramHeader& header);
/// A whole program as text (header, blocks, "M30"), as AxisProgramWriter writes it: for programs
/// small enough to be written together with other files (writeFilesAtomically).
QByteArray formatAxisProgram(const AxisProgramHeader& header, const std::vector<model::AxisBlock>& blocks,
                             const model::AxisLetters& letters = {});

/// Writes a program as a stream onto an AtomicStreamWriter: header, the modes line
/// "G90 G21 G93", the blocks, then "M30" on commit. The target is replaced only by commit().
class AxisProgramWriter final {
public:
    AxisProgramWriter(const QString& path, model::AxisLetters letters = {});
    std::expected<void, FileError> open(const AxisProgramHeader& header);
    std::expected<void, FileError> write(const model::AxisBlock& block);
    /// Ends the program with M30 and replaces the target.
    std::expected<void, FileError> commit();
    qint64 blocksWritten() const { return m_blocks; }

private:
    AtomicStreamWriter m_out;
    model::AxisLetters m_letters;
    qint64 m_blocks = 0;
    QByteArray m_line;
};

/// What a reader learnt of a program besides its blocks.
struct AxisProgramInfo {
    AxisProgramHeader header;
    qint64 blocks = 0;       ///< blocks passed to the callback (comments included)
    qint64 motionBlocks = 0; ///< G00/G01 blocks
};

/// Called for each block in order; an error stops the reading and is returned (with the
/// block's line when the callback sets it).
using AxisBlockSink = std::function<std::expected<void, FileError>(const model::AxisBlock&)>;

/// Reads an axis program strictly: the first line "(hybridcal <kind> program)", metadata
/// comments, then blocks of the subset (N numbers, G00 G01 G04 G21 G90 G93 G94, the five axis
/// words, F, P, M/S/T words, comments). Refused with file:line:column: G91 (incremental), G20
/// (inches), any other G word, an unknown address, a malformed number, a motion block without
/// all five axis words, G01 without inverse-time mode or F, A jumping by more than 180°,
/// anything after M30, a missing M30.
std::expected<AxisProgramInfo, FileError> readAxisProgram(const QString& path, const AxisBlockSink& onBlock,
                                                          const model::AxisLetters& letters = {});

} // namespace hc::storage
