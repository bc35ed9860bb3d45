#include "storage/NcWords.h"

#include "storage/DisplayText.h"

#include <charconv>
#include <cmath>

using namespace Qt::Literals::StringLiterals;

namespace hc::storage {

std::optional<NcLexError> scanNcBlock(std::string_view line, std::size_t begin, std::size_t end, NcComments comments,
                                      std::vector<NcWord>& words, std::vector<std::string_view>& commentTexts)
{
    words.clear();
    commentTexts.clear();
    const auto isBlank = [](char c) { return c == ' ' || c == '\t'; };
    const auto isLetter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); };
    std::size_t i = begin;
    while (i < end) {
        const char c = line[i];
        if (isBlank(c)) {
            ++i;
            continue;
        }
        if (c == '(') {
            const std::size_t close = line.find(')', i);
            if (close == std::string_view::npos || close >= end)
                return NcLexError{static_cast<int>(i) + 1, u"comment is not closed"_s};
            if (comments == NcComments::Last && close + 1 != end) {
                std::size_t next = close + 1;
                while (isBlank(line[next]))
                    ++next;
                return NcLexError{static_cast<int>(next) + 1, u"a comment ends the block; nothing may follow it"_s};
            }
            commentTexts.push_back(line.substr(i + 1, close - i - 1));
            i = close + 1;
            continue;
        }
        if (c == ';') {
            commentTexts.push_back(line.substr(i + 1, end - i - 1));
            break;
        }
        const char letter = (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c;
        if (letter < 'A' || letter > 'Z')
            return NcLexError{static_cast<int>(i) + 1, u"'%1' is not the letter of a word"_s.arg(displayText(std::string_view(&c, 1)))};
        std::size_t j = i + 1;
        while (j < end && !isBlank(line[j]) && line[j] != '(' && line[j] != ';' && !isLetter(line[j]))
            ++j;
        words.push_back(NcWord{letter, line.substr(i + 1, j - i - 1), static_cast<int>(i) + 1});
        i = j;
    }
    return std::nullopt;
}

std::optional<double> ncDecimal(std::string_view text)
{
    std::size_t i = 0;
    if (i < text.size() && (text[i] == '+' || text[i] == '-'))
        ++i;
    std::size_t digits = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9')
        ++i, ++digits;
    if (i < text.size() && text[i] == '.') {
        ++i;
        while (i < text.size() && text[i] >= '0' && text[i] <= '9')
            ++i, ++digits;
    }
    if (digits == 0 || i != text.size())
        return std::nullopt;
    std::string_view body = text;
    if (body.front() == '+')
        body.remove_prefix(1);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
    if (ec != std::errc() || ptr != body.data() + body.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

} // namespace hc::storage
