#include "storage/AxisProgramFile.h"

#include "storage/DisplayText.h"
#include "storage/LineReader.h"
#include "storage/NcWords.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

using model::AxisBlock;

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

/// A comment's text with its parentheses replaced, so that it stays one comment.
std::string commentText(std::string_view text)
{
    std::string out(text);
    for (char& c : out) {
        if (c == '(')
            c = '[';
        else if (c == ')')
            c = ']';
        else if (c == '\n' || c == '\r')
            c = ' ';
    }
    return out;
}

void appendFixed(QByteArray& line, char letter, double value)
{
    // std::to_chars rounds exactly as "%.6f" does, at a fraction of printf's cost (a program of a
    // million blocks writes five of these a block).
    char buffer[400];
    buffer[0] = letter;
    const auto result = std::to_chars(buffer + 1, buffer + sizeof buffer, value == 0 ? 0.0 : value, std::chars_format::fixed, 6);
    line.append(buffer, static_cast<qsizetype>(result.ptr - buffer));
}

/// Shortest decimal text (no exponent) that holds `value` to nine significant digits: the digits
/// of "%.*f" (std::to_chars with a precision rounds exactly as printf does), trailing zeros dropped.
void appendPlain(QByteArray& line, char letter, double value)
{
    char buffer[400]; // a double in fixed notation has at most 309 integer digits
    int decimals = 9 - static_cast<int>(std::floor(std::log10(std::max(std::abs(value), 1e-12)))) - 1;
    decimals = std::clamp(decimals, 0, 12);
    buffer[0] = letter;
    const auto result = std::to_chars(buffer + 1, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    auto n = static_cast<qsizetype>(result.ptr - buffer);
    // Trailing zeros (and a trailing point) carry nothing.
    if (decimals > 0) {
        while (n > 2 && buffer[n - 1] == '0')
            --n;
        if (buffer[n - 1] == '.')
            --n;
    }
    line.append(buffer, n);
}

} // namespace

QByteArray formatAxisBlock(const AxisBlock& block, const model::AxisLetters& letters)
{
    QByteArray line;
    line.reserve(112);
    appendAxisBlock(line, block, letters);
    return line;
}

void appendAxisBlock(QByteArray& line, const AxisBlock& block, const model::AxisLetters& letters)
{
    auto axes = [&] {
        for (int i = 0; i < 5; ++i) {
            line.append(' ');
            appendFixed(line, letters.letters[static_cast<std::size_t>(i)], block.axes[i]);
        }
    };
    switch (block.kind) {
    case AxisBlock::Kind::Rapid:
        line.append("G00");
        axes();
        break;
    case AxisBlock::Kind::Feed:
        line.append("G01");
        axes();
        line.append(' ');
        appendPlain(line, 'F', block.inverseTimeFeed);
        break;
    case AxisBlock::Kind::Dwell:
        line.append("G04 ");
        appendPlain(line, 'P', block.dwellSeconds);
        break;
    case AxisBlock::Kind::Code:
        line.append(block.text.data(), static_cast<qsizetype>(block.text.size()));
        break;
    case AxisBlock::Kind::Comment:
        line.append('(');
        line.append(commentText(block.text).c_str());
        line.append(')');
        return;
    }
    if (!block.comment.empty()) {
        line.append(" (");
        line.append(commentText(block.comment).c_str());
        line.append(')');
    }
}

AxisProgramWriter::AxisProgramWriter(const QString& path, model::AxisLetters letters)
    : m_out(path), m_letters(letters)
{
}

QByteArray formatAxisProgramHeader(const AxisProgramHeader& header)
{
    QByteArray text = "(hybridcal " + QByteArray::fromStdString(commentText(header.kind)) + " program)\n";
    for (const auto& [key, value] : header.metadata)
        text += '(' + QByteArray::fromStdString(commentText(key)) + ": " + QByteArray::fromStdString(commentText(value)) + ")\n";
    text += "G90 G21 G93\n";
    return text;
}

QByteArray formatAxisProgram(const AxisProgramHeader& header, const std::vector<AxisBlock>& blocks, const model::AxisLetters& letters)
{
    QByteArray text = formatAxisProgramHeader(header);
    text.reserve(text.size() + 72 * static_cast<qsizetype>(blocks.size()) + 8);
    for (const AxisBlock& block : blocks) {
        appendAxisBlock(text, block, letters);
        text += '\n';
    }
    text += "M30\n";
    return text;
}

std::expected<void, FileError> AxisProgramWriter::open(const AxisProgramHeader& header)
{
    if (auto opened = m_out.open(); !opened)
        return opened;
    return m_out.write(formatAxisProgramHeader(header));
}

std::expected<void, FileError> AxisProgramWriter::write(const AxisBlock& block)
{
    m_line.truncate(0); // keeps the capacity: no allocation a block
    appendAxisBlock(m_line, block, m_letters);
    m_line.append('\n');
    ++m_blocks;
    return m_out.write(m_line);
}

std::expected<void, FileError> AxisProgramWriter::commit()
{
    if (auto ended = m_out.write("M30\n"); !ended)
        return ended;
    return m_out.commit();
}

std::expected<AxisProgramInfo, FileError> readAxisProgram(const QString& path, const AxisBlockSink& onBlock,
                                                          const model::AxisLetters& letters)
{
    if (const std::string problem = letters.problem(); !problem.empty())
        return std::unexpected(FileError{path, 0, 0, qs(problem)});
    LineReader reader(path);
    if (reader.openError())
        return std::unexpected(*reader.openError());
    AxisProgramInfo info;
    std::string_view line;
    bool headerDone = false;   // a line other than a metadata comment was seen
    bool ended = false;        // M30 seen
    bool inverseTime = false;  // G93 active
    bool absoluteSeen = false; // G90 given
    enum class Motion { None, Rapid, Feed } motion = Motion::None;
    std::optional<double> lastA;
    int lastALine = 0;
    std::vector<NcWord> words;
    std::vector<std::string_view> comments;
    auto fail = [&](int column, const QString& message) { return std::unexpected(reader.errorAt(column, message)); };

    while (true) {
        auto more = reader.next(line);
        if (!more)
            return std::unexpected(more.error());
        if (!*more)
            break;
        // Leading blanks count in columns; the text itself is trimmed.
        std::size_t first = 0;
        while (first < line.size() && (line[first] == ' ' || line[first] == '\t'))
            ++first;
        std::size_t last = line.size();
        while (last > first && (line[last - 1] == ' ' || line[last - 1] == '\t'))
            --last;
        const std::string_view text = line.substr(first, last - first);
        if (reader.lineNumber() == 1) {
            constexpr std::string_view prefix = "(hybridcal ", suffix = " program)";
            if (!text.starts_with(prefix) || !text.ends_with(suffix) || text.size() <= prefix.size() + suffix.size())
                return fail(1, u"not a hybridcal axis program: the first line must be '(hybridcal <kind> program)'"_s);
            info.header.kind = std::string(text.substr(prefix.size(), text.size() - prefix.size() - suffix.size()));
            continue;
        }
        if (text.empty())
            continue;
        if (ended)
            return fail(static_cast<int>(first) + 1, u"nothing may follow M30"_s);
        if (text.front() == '(' && text.back() == ')' && text.find(')') == text.size() - 1) {
            const std::string_view inner = text.substr(1, text.size() - 2);
            const std::size_t colon = inner.find(": ");
            if (!headerDone && colon != std::string_view::npos && colon > 0) {
                info.header.metadata.emplace_back(std::string(inner.substr(0, colon)), std::string(inner.substr(colon + 2)));
                continue;
            }
            AxisBlock comment;
            comment.kind = AxisBlock::Kind::Comment;
            comment.text = std::string(inner);
            comment.line = reader.lineNumber();
            ++info.blocks;
            if (onBlock)
                if (auto r = onBlock(comment); !r)
                    return std::unexpected(r.error());
            continue;
        }
        headerDone = true;

        // Words, then an optional trailing comment.
        if (const auto e = scanNcBlock(line, first, last, NcComments::Last, words, comments))
            return fail(e->column, e->message);
        const std::string trailing = comments.empty() ? std::string() : std::string(comments.front());

        AxisBlock block;
        block.line = reader.lineNumber();
        block.comment = trailing;
        std::array<std::optional<double>, 5> axis;
        std::optional<double> feed, dwell;
        std::optional<Motion> blockMotion;
        bool dwellWord = false;
        std::string codes;
        for (const NcWord& w : words) {
            const auto value = ncDecimal(w.number);
            if (!value)
                return fail(w.column, u"word %1: '%2' is not a number"_s.arg(QChar::fromLatin1(w.letter), displayText(w.number)));
            if (w.letter == 'N')
                continue;
            if (w.letter == 'G') {
                const double g = *value;
                if (g == 0)
                    blockMotion = Motion::Rapid;
                else if (g == 1)
                    blockMotion = Motion::Feed;
                else if (g == 4)
                    dwellWord = true;
                else if (g == 90)
                    absoluteSeen = true;
                else if (g == 91)
                    return fail(w.column, u"G91 (incremental axis words) is not accepted; axis programs are absolute (G90)"_s);
                else if (g == 20)
                    return fail(w.column, u"G20 (inches) is not accepted; axis programs are in millimetres (G21)"_s);
                else if (g == 21)
                    ;
                else if (g == 93)
                    inverseTime = true;
                else if (g == 94)
                    inverseTime = false;
                else
                    return fail(w.column, u"G%1 is not part of the axis-program subset"_s.arg(qs(w.number)));
                continue;
            }
            if (w.letter == 'F') {
                feed = *value;
                continue;
            }
            if (w.letter == 'P') {
                dwell = *value;
                continue;
            }
            if (w.letter == 'M' || w.letter == 'S' || w.letter == 'T') {
                if (w.letter == 'M' && *value == 30) {
                    ended = true;
                    continue;
                }
                if (!codes.empty())
                    codes += ' ';
                codes += w.letter;
                codes += std::string(w.number);
                continue;
            }
            bool known = false;
            for (std::size_t a = 0; a < 5; ++a)
                if (letters.letters[a] == w.letter) {
                    if (axis[a])
                        return fail(w.column, u"axis word %1 given twice in one block"_s.arg(QChar::fromLatin1(w.letter)));
                    axis[a] = *value;
                    known = true;
                }
            if (!known)
                return fail(w.column, u"word %1 is not part of the axis-program subset"_s.arg(QChar::fromLatin1(w.letter)));
        }
        const bool anyAxis = axis[0] || axis[1] || axis[2] || axis[3] || axis[4];
        if (blockMotion)
            motion = *blockMotion;
        const int startColumn = static_cast<int>(first) + 1;
        if (dwellWord) {
            if (anyAxis || blockMotion)
                return fail(startColumn, u"G04 must be a block of its own"_s);
            if (!dwell || *dwell < 0)
                return fail(startColumn, u"G04 needs a dwell time P in seconds (≥ 0)"_s);
            block.kind = AxisBlock::Kind::Dwell;
            block.dwellSeconds = *dwell;
        } else if (anyAxis) {
            if (!absoluteSeen)
                return fail(startColumn, u"a motion block before G90: axis programs are absolute"_s);
            if (motion == Motion::None)
                return fail(startColumn, u"axis words without G00 or G01"_s);
            for (std::size_t a = 0; a < 5; ++a)
                if (!axis[a])
                    return fail(startColumn, u"motion block without axis word %1: every motion block carries all five"_s
                                                 .arg(QChar::fromLatin1(letters.letters[a])));
            for (int a = 0; a < 5; ++a)
                block.axes[a] = *axis[static_cast<std::size_t>(a)];
            if (lastA && std::abs(block.axes[3] - *lastA) > 180.0)
                return fail(startColumn, u"%1 jumps by %2° from line %3; θ4 must be unwrapped (at most 180° a block)"_s
                                             .arg(QChar::fromLatin1(letters.letters[3]))
                                             .arg(std::abs(block.axes[3] - *lastA), 0, 'f', 3)
                                             .arg(lastALine));
            lastA = block.axes[3];
            lastALine = block.line;
            if (motion == Motion::Feed) {
                if (!inverseTime)
                    return fail(startColumn, u"G01 needs inverse-time feed (G93)"_s);
                if (!feed || *feed <= 0)
                    return fail(startColumn, u"G01 in inverse-time mode needs a positive F on every block"_s);
                block.kind = AxisBlock::Kind::Feed;
                block.inverseTimeFeed = *feed;
            } else {
                block.kind = AxisBlock::Kind::Rapid;
            }
            ++info.motionBlocks;
        } else if (!codes.empty()) {
            block.kind = AxisBlock::Kind::Code;
            block.text = codes;
        } else if (feed || dwell) {
            return fail(startColumn, u"F or P without a motion or dwell block"_s);
        } else {
            continue; // a modes-only block (G90 G21 G93) or an M30 alone
        }
        if (!codes.empty() && block.kind != AxisBlock::Kind::Code)
            return fail(startColumn, u"M, S and T words must be a block of their own"_s);
        ++info.blocks;
        if (onBlock)
            if (auto r = onBlock(block); !r)
                return std::unexpected(r.error());
    }
    if (reader.lineNumber() == 0)
        return std::unexpected(FileError{path, 0, 0, u"file is empty"_s});
    if (!ended)
        return std::unexpected(FileError{path, reader.lineNumber(), 0, u"the program does not end with M30"_s});
    return info;
}

} // namespace hc::storage
