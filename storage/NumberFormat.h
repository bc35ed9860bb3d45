#pragma once

#include <QByteArray>
#include <QString>

#include <charconv>
#include <optional>
#include <string_view>

namespace hc::storage {

/// Shortest text that reads back as exactly the same double ('.' decimal separator).
inline QByteArray formatNumber(double value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return QByteArray(buffer, static_cast<qsizetype>(result.ptr - buffer));
}

/// Strict parse of a whole cell as a finite double: no NaN, no infinity, no trailing text.
inline std::optional<double> parseNumber(std::string_view text)
{
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t'))
        text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
        text.remove_suffix(1);
    if (text.empty())
        return std::nullopt;
    if (text.front() == '+')
        text.remove_prefix(1);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value,
                                           std::chars_format::general);
    if (ec != std::errc() || ptr != text.data() + text.size())
        return std::nullopt;
    if (!(value == value) || value > 1.7976931348623157e308 || value < -1.7976931348623157e308)
        return std::nullopt;
    return value;
}

} // namespace hc::storage
