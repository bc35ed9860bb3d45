#pragma once

// The word scanning of the RS-274 readers (AxisProgramFile, ToolPathFile): a block's words
// (letter and number text, with the column each starts at) and its comments, "( … )" and
// "; …" to the end of the line, and the strict decimal of a word's number.

#include <QString>

#include <optional>
#include <string_view>
#include <vector>

namespace hc::storage {

/// One word of a block: its letter (upper case), its number text and its column (1-based).
struct NcWord {
    char letter = 0;
    std::string_view number;
    int column = 0;
};

/// Where a block's "( … )" comments may stand.
enum class NcComments {
    Anywhere, ///< between words too (tool paths)
    Last,     ///< one comment, ending the block (axis programs)
};

/// Why a block cannot be read, at `column` (1-based) of its line.
struct NcLexError {
    int column = 0;
    QString message;
};

/// The words and comments (their text as written, inside the parentheses or after ';') of
/// line[begin, end): an unclosed comment, text after a comment that must end the block, or a
/// character that is not a word's letter is an error.
std::optional<NcLexError> scanNcBlock(std::string_view line, std::size_t begin, std::size_t end, NcComments comments,
                                      std::vector<NcWord>& words, std::vector<std::string_view>& commentTexts);

/// A word's number: optional sign, digits, optional point and digits (no exponent), as NC
/// programs write them; nullopt for anything else or a value that is not finite.
std::optional<double> ncDecimal(std::string_view text);

} // namespace hc::storage
