#include "storage/ToolPathFile.h"

#include "storage/DisplayText.h"
#include "storage/LineReader.h"
#include "storage/NcWords.h"
#include "storage/NumberFormat.h"

#include <QFileInfo>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

namespace {

using model::ToolPathItem;

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

std::string_view trimmed(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

int columnOf(std::string_view line, std::string_view part) { return static_cast<int>(part.data() - line.data()) + 1; }

constexpr std::string_view kCsvFirstLine = "# hybridcal tool path";

bool isZeroVector(const Eigen::Vector3d& v) { return !(v.norm() > 1e-12); }

/// The next line of `reader` (false at the end), with the progress every 4096 lines.
std::expected<bool, FileError> nextLine(LineReader& reader, std::string_view& line, const ToolPathProgress& onProgress)
{
    auto more = reader.next(line);
    if (more && *more && onProgress && (reader.lineNumber() & 4095) == 0)
        onProgress(reader.position(), reader.size());
    return more;
}

/// Hands each item to the sink, counting the items and the points among them.
struct Delivery {
    ToolPathInfo& info;
    const ToolPathSink& onItem;
    std::expected<void, FileError> operator()(const ToolPathItem& item) const
    {
        ++info.items;
        if (item.kind == ToolPathItem::Kind::Point)
            ++info.points;
        return onItem ? onItem(item) : std::expected<void, FileError>{};
    }
};

/// A point of line `line`: rapid, or at the feed in force; nullopt for a feed move before any
/// feed was given (the format's own error).
std::optional<ToolPathItem> pointItem(int line, const Eigen::Vector3d& position, const Eigen::Vector3d& toolVector, bool rapid,
                                      std::optional<double> feed)
{
    if (!rapid && !feed)
        return std::nullopt;
    ToolPathItem item;
    item.line = line;
    item.position = position;
    item.toolVector = toolVector;
    item.rapid = rapid;
    if (!rapid)
        item.feedMmPerMin = *feed;
    return item;
}

// ---------------------------------------------------------------------------------------------
// CSV: "# hybridcal tool path", header x_mm,y_mm,z_mm,i,j,k[,feed_mm_per_min], one point a row.

std::expected<ToolPathInfo, FileError> readCsv(LineReader& reader, const ToolPathSink& onItem, const ToolPathProgress& onProgress)
{
    ToolPathInfo info;
    info.format = ToolPathFormat::Csv;
    std::string_view line;
    bool headerSeen = false;
    std::vector<std::string_view> cells;
    std::vector<int> columns;
    static constexpr std::array<std::string_view, 7> kColumns{"x_mm", "y_mm", "z_mm", "i", "j", "k", "feed_mm_per_min"};
    std::size_t expected = 6;
    auto fail = [&](int column, const QString& message) { return std::unexpected(reader.errorAt(column, message)); };
    while (true) {
        auto more = nextLine(reader, line, onProgress);
        if (!more)
            return std::unexpected(more.error());
        if (!*more)
            break;
        if (reader.lineNumber() == 1) {
            if (trimmed(line) != kCsvFirstLine)
                return fail(1, u"not a hybridcal tool path: the first line must be '# hybridcal tool path'"_s);
            continue;
        }
        const std::string_view text = trimmed(line);
        if (text.empty() || text.front() == '#')
            continue; // metadata and notes: kept out of the program (it writes its own)
        splitCsvLine(line, cells, columns);
        if (!headerSeen) {
            if (cells.size() < 6 || cells.size() > 7)
                return fail(1, u"header must be x_mm,y_mm,z_mm,i,j,k with an optional feed_mm_per_min (found %1 columns)"_s
                                   .arg(cells.size()));
            for (std::size_t c = 0; c < cells.size(); ++c)
                if (cells[c] != kColumns[c])
                    return fail(columns[c], u"column %1 must be '%2', found '%3'"_s.arg(c + 1).arg(qs(kColumns[c]), displayText(cells[c])));
            expected = cells.size();
            info.feedGiven = expected == 7;
            headerSeen = true;
            continue;
        }
        if (cells.size() != expected)
            return fail(1, u"%1 cells where the header has %2"_s.arg(cells.size()).arg(expected));
        std::array<double, 7> v{};
        for (std::size_t c = 0; c < expected; ++c) {
            const auto value = parseNumber(cells[c]);
            if (!value)
                return fail(columns[c], u"%1: '%2' is not a finite number"_s.arg(qs(kColumns[c]), displayText(cells[c])));
            v[c] = *value;
        }
        ToolPathItem item;
        item.line = reader.lineNumber();
        item.position = {v[0], v[1], v[2]};
        item.toolVector = {v[3], v[4], v[5]};
        if (isZeroVector(item.toolVector))
            return fail(columns[3], u"the tool vector (i, j, k) is zero"_s);
        if (expected == 7) {
            if (!(v[6] > 0))
                return fail(columns[6], u"feed_mm_per_min must be positive"_s);
            item.feedMmPerMin = v[6];
        }
        ++info.items;
        ++info.points;
        if (onItem)
            if (auto r = onItem(item); !r)
                return std::unexpected(r.error());
    }
    if (reader.lineNumber() == 0)
        return std::unexpected(FileError{reader.fileName(), 0, 0, u"file is empty"_s});
    if (!headerSeen)
        return std::unexpected(FileError{reader.fileName(), reader.lineNumber(), 0, u"no header x_mm,y_mm,z_mm,i,j,k"_s});
    return info;
}

// ---------------------------------------------------------------------------------------------
// G-code subset.

/// The G number as written, compared as a decimal ("01" is 1, "43.4").
bool isG(double value, double code) { return std::abs(value - code) < 1e-9; }

std::expected<ToolPathInfo, FileError> readGCode(LineReader& reader, const ToolPathSink& onItem, const ToolPathProgress& onProgress)
{
    ToolPathInfo info;
    info.format = ToolPathFormat::GCode;
    std::string_view line;
    std::vector<NcWord> words;
    std::vector<std::string_view> comments;
    enum class Motion { None, Rapid, Feed } motion = Motion::None;
    std::array<std::optional<double>, 6> modal; // X Y Z I J K
    std::optional<double> feed;
    bool ended = false;
    int endLine = 0;
    auto fail = [&](int column, const QString& message) { return std::unexpected(reader.errorAt(column, message)); };
    const Delivery deliver{info, onItem};

    while (true) {
        auto more = nextLine(reader, line, onProgress);
        if (!more)
            return std::unexpected(more.error());
        if (!*more)
            break;
        const std::string_view text = trimmed(line);
        if (text.empty() || text == "%")
            continue;
        const int lineNo = reader.lineNumber();

        // Words and comments: "( … )" anywhere, "; …" to the end of the line.
        const auto begin = static_cast<std::size_t>(text.data() - line.data());
        if (const auto e = scanNcBlock(line, begin, begin + text.size(), NcComments::Anywhere, words, comments))
            return fail(e->column, e->message);

        std::array<std::optional<double>, 6> given;
        std::optional<Motion> blockMotion;
        int motionColumn = 0;
        bool dwellWord = false;
        std::optional<double> dwell;
        std::optional<double> blockFeed;
        std::string codes;
        bool endWord = false;
        for (const NcWord& w : words) {
            const auto value = ncDecimal(w.number);
            if (!value)
                return fail(w.column, u"word %1: '%2' is not a number"_s.arg(QChar::fromLatin1(w.letter), displayText(w.number)));
            switch (w.letter) {
            case 'N':
            case 'H': // the tool-length register of G43.4/G43.5: read, not copied
                continue;
            case 'G': {
                const double g = *value;
                if (isG(g, 0) || isG(g, 1)) {
                    if (blockMotion)
                        return fail(w.column, u"two motion words in one block"_s);
                    blockMotion = isG(g, 0) ? Motion::Rapid : Motion::Feed;
                    motionColumn = w.column;
                } else if (isG(g, 4)) {
                    dwellWord = true;
                } else if (isG(g, 91)) {
                    return fail(w.column, u"G91 (incremental positions) is not accepted; the tool path must be absolute (G90)"_s);
                } else if (isG(g, 20)) {
                    return fail(w.column, u"G20 (inches) is not accepted; the tool path must be in millimetres (G21)"_s);
                } else if (isG(g, 90) || isG(g, 21) || isG(g, 94) || isG(g, 17) || isG(g, 18) || isG(g, 19) || isG(g, 40)
                           || isG(g, 49) || isG(g, 43.4) || isG(g, 43.5)) {
                    // mode words: read, never copied (the output sets its own modes)
                } else {
                    return fail(w.column, u"G%1 is not part of the tool-path subset (G00 G01 G04 G17-G19 G21 G40 G43.4 G43.5 G49 "
                                          u"G90 G94)"_s.arg(qs(w.number)));
                }
                continue;
            }
            case 'X': case 'Y': case 'Z': case 'I': case 'J': case 'K': {
                constexpr std::string_view order = "XYZIJK";
                const std::size_t a = order.find(w.letter);
                if (given[a])
                    return fail(w.column, u"word %1 given twice in one block"_s.arg(QChar::fromLatin1(w.letter)));
                given[a] = *value;
                continue;
            }
            case 'F':
                if (!(*value > 0))
                    return fail(w.column, u"the feed F must be positive"_s);
                blockFeed = *value;
                continue;
            case 'P':
                dwell = *value;
                continue;
            case 'M':
                if (isG(*value, 30) || isG(*value, 2)) {
                    endWord = true; // the output ends with its own M30
                    continue;
                }
                [[fallthrough]];
            case 'S':
            case 'T':
                if (!codes.empty())
                    codes += ' ';
                codes += w.letter;
                codes += std::string(w.number);
                continue;
            default:
                return fail(w.column, u"word %1 is not part of the tool-path subset (G N X Y Z I J K F P M S T H)"_s
                                          .arg(QChar::fromLatin1(w.letter)));
            }
        }
        const bool anyAxis = std::any_of(given.begin(), given.end(), [](const auto& v) { return v.has_value(); });
        const int startColumn = columnOf(line, text);
        if (ended && (!words.empty()))
            return fail(startColumn, u"nothing may follow the program end (M02/M30) of line %1"_s.arg(endLine));

        for (const std::string_view comment : comments) {
            ToolPathItem item;
            item.kind = ToolPathItem::Kind::Comment;
            item.text = std::string(trimmed(comment));
            item.line = lineNo;
            if (auto r = deliver(item); !r)
                return std::unexpected(r.error());
        }
        if (blockFeed) {
            feed = blockFeed;
            info.feedGiven = true;
        }
        if (!codes.empty()) {
            ToolPathItem item;
            item.kind = ToolPathItem::Kind::Code;
            item.text = codes;
            item.line = lineNo;
            if (auto r = deliver(item); !r)
                return std::unexpected(r.error());
        }
        if (dwellWord) {
            if (anyAxis || blockMotion)
                return fail(startColumn, u"G04 must be a block of its own"_s);
            if (!dwell || *dwell < 0)
                return fail(startColumn, u"G04 needs a dwell time P in seconds (≥ 0)"_s);
            ToolPathItem item;
            item.kind = ToolPathItem::Kind::Dwell;
            item.dwellSeconds = *dwell;
            item.line = lineNo;
            if (auto r = deliver(item); !r)
                return std::unexpected(r.error());
        } else if (dwell) {
            return fail(startColumn, u"P without G04"_s);
        }
        if (blockMotion)
            motion = *blockMotion;
        if (anyAxis) {
            if (motion == Motion::None)
                return fail(startColumn, u"positions before any G00 or G01"_s);
            for (std::size_t a = 0; a < 6; ++a)
                if (given[a])
                    modal[a] = given[a];
            constexpr std::string_view order = "XYZIJK";
            for (std::size_t a = 0; a < 6; ++a)
                if (!modal[a])
                    return fail(startColumn, u"the first motion must give the position X Y Z and the tool vector I J K (%1 is missing)"_s
                                                 .arg(QChar::fromLatin1(order[a])));
            const Eigen::Vector3d toolVector(*modal[3], *modal[4], *modal[5]);
            if (isZeroVector(toolVector)) {
                int column = startColumn;
                for (const NcWord& w : words)
                    if (w.letter == 'I' || w.letter == 'J' || w.letter == 'K') {
                        column = w.column;
                        break;
                    }
                return fail(column, u"the tool vector (I, J, K) is zero"_s);
            }
            const auto item = pointItem(lineNo, {*modal[0], *modal[1], *modal[2]}, toolVector, motion == Motion::Rapid, feed);
            if (!item)
                return fail(motionColumn > 0 ? motionColumn : startColumn, u"G01 before any feed F"_s);
            if (auto r = deliver(*item); !r)
                return std::unexpected(r.error());
        }
        if (endWord) {
            ended = true;
            endLine = lineNo;
        }
    }
    if (reader.lineNumber() == 0)
        return std::unexpected(FileError{reader.fileName(), 0, 0, u"file is empty"_s});
    return info;
}

// ---------------------------------------------------------------------------------------------
// APT CL data: GOTO/x,y,z,i,j,k, FEDRAT/f, RAPID; other records become comments.

bool equalsIgnoringCase(std::string_view a, std::string_view b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto up = [](char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; };
        if (up(a[i]) != up(b[i]))
            return false;
    }
    return true;
}

std::expected<ToolPathInfo, FileError> readApt(LineReader& reader, const ToolPathSink& onItem, const ToolPathProgress& onProgress)
{
    ToolPathInfo info;
    info.format = ToolPathFormat::Apt;
    std::string_view line;
    std::vector<std::string_view> cells;
    std::vector<int> columns;
    std::optional<double> feed;
    std::optional<Eigen::Vector3d> toolVector;
    bool rapidNext = false;
    auto fail = [&](int column, const QString& message) { return std::unexpected(reader.errorAt(column, message)); };
    const Delivery deliver{info, onItem};
    while (true) {
        auto more = nextLine(reader, line, onProgress);
        if (!more)
            return std::unexpected(more.error());
        if (!*more)
            break;
        const std::string_view text = trimmed(line);
        if (text.empty())
            continue;
        const std::size_t slash = text.find('/');
        const std::string_view major = trimmed(text.substr(0, slash));
        const std::string_view minor = slash == std::string_view::npos ? std::string_view{} : text.substr(slash + 1);
        const bool isGoto = equalsIgnoringCase(major, "GOTO");
        const bool isFedrat = equalsIgnoringCase(major, "FEDRAT");
        if ((isGoto || isFedrat) && text.back() == '$')
            return fail(columnOf(line, text) + static_cast<int>(text.size()) - 1, u"continued records ($) are not accepted for GOTO and FEDRAT"_s);
        if (isGoto) {
            if (slash == std::string_view::npos)
                return fail(columnOf(line, text), u"GOTO needs /x,y,z,i,j,k"_s);
            splitCsvLine(minor, cells, columns);
            const int base = columnOf(line, minor) - 1;
            if (cells.size() != 3 && cells.size() != 6)
                return fail(columnOf(line, minor), u"GOTO takes x,y,z,i,j,k (or x,y,z keeping the tool vector); found %1 values"_s
                                                       .arg(cells.size()));
            std::array<double, 6> v{};
            for (std::size_t c = 0; c < cells.size(); ++c) {
                const auto value = parseNumber(cells[c]);
                if (!value)
                    return fail(base + columns[c], u"'%1' is not a finite number"_s.arg(displayText(cells[c])));
                v[c] = *value;
            }
            if (cells.size() == 6) {
                const Eigen::Vector3d given(v[3], v[4], v[5]);
                if (isZeroVector(given))
                    return fail(base + columns[3], u"the tool vector (i, j, k) is zero"_s);
                toolVector = given;
            } else if (!toolVector) {
                return fail(columnOf(line, minor), u"the first GOTO must give the tool vector: GOTO/x,y,z,i,j,k"_s);
            }
            const auto item = pointItem(reader.lineNumber(), {v[0], v[1], v[2]}, *toolVector, std::exchange(rapidNext, false), feed);
            if (!item)
                return fail(columnOf(line, text), u"GOTO before any FEDRAT (or RAPID)"_s);
            if (auto r = deliver(*item); !r)
                return std::unexpected(r.error());
            continue;
        }
        if (isFedrat) {
            splitCsvLine(minor, cells, columns);
            const int base = columnOf(line, minor) - 1;
            std::optional<double> value;
            for (std::size_t c = 0; c < cells.size(); ++c) {
                if (equalsIgnoringCase(cells[c], "MMPM"))
                    continue;
                if (equalsIgnoringCase(cells[c], "IPM") || equalsIgnoringCase(cells[c], "IPR") || equalsIgnoringCase(cells[c], "MMPR"))
                    return fail(base + columns[c], u"FEDRAT in %1 is not accepted; give mm per minute (MMPM)"_s.arg(qs(cells[c])));
                const auto number = parseNumber(cells[c]);
                if (!number || value)
                    return fail(base + columns[c], u"FEDRAT takes one feed in mm per minute; '%1' is not one"_s.arg(displayText(cells[c])));
                value = number;
            }
            if (!value || !(*value > 0))
                return fail(slash == std::string_view::npos ? columnOf(line, text) : columnOf(line, minor),
                            u"FEDRAT needs a positive feed in mm per minute"_s);
            feed = value;
            info.feedGiven = true;
            continue;
        }
        if (equalsIgnoringCase(major, "RAPID") && trimmed(minor).empty()) {
            rapidNext = true;
            continue;
        }
        // Any other record (PARTNO, CUTTER, MULTAX, $$ comments, FINI …) is kept as a comment.
        ToolPathItem item;
        item.kind = ToolPathItem::Kind::Comment;
        item.text = std::string(text.starts_with("$$") ? trimmed(text.substr(2)) : text);
        item.line = reader.lineNumber();
        if (auto r = deliver(item); !r)
            return std::unexpected(r.error());
    }
    if (reader.lineNumber() == 0)
        return std::unexpected(FileError{reader.fileName(), 0, 0, u"file is empty"_s});
    return info;
}

} // namespace

std::expected<ToolPathFormat, FileError> detectToolPathFormat(const QString& path)
{
    LineReader reader(path);
    if (reader.openError())
        return std::unexpected(*reader.openError());
    std::string_view line;
    auto first = reader.next(line);
    if (!first)
        return std::unexpected(first.error());
    const QString suffix = QFileInfo(path).suffix().toLower();
    if ((*first && trimmed(line) == kCsvFirstLine) || suffix == u"csv")
        return ToolPathFormat::Csv;
    if (suffix == u"apt" || suffix == u"cl" || suffix == u"cls" || suffix == u"aptsource")
        return ToolPathFormat::Apt;
    return ToolPathFormat::GCode;
}

std::expected<ToolPathInfo, FileError> readToolPath(const QString& path, ToolPathFormat format, const ToolPathSink& onItem,
                                                    const ToolPathProgress& onProgress)
{
    LineReader reader(path);
    if (reader.openError())
        return std::unexpected(*reader.openError());
    switch (format) {
    case ToolPathFormat::Csv:
        return readCsv(reader, onItem, onProgress);
    case ToolPathFormat::Apt:
        return readApt(reader, onItem, onProgress);
    case ToolPathFormat::GCode:
        break;
    }
    return readGCode(reader, onItem, onProgress);
}

std::expected<ToolPathInfo, FileError> readToolPath(const QString& path, const ToolPathSink& onItem)
{
    const auto format = detectToolPathFormat(path);
    if (!format)
        return std::unexpected(format.error());
    return readToolPath(path, *format, onItem);
}

} // namespace hc::storage
