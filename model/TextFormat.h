#pragma once

#include <cstdio>
#include <string>

namespace hc::model {

/// printf-style formatting into a std::string (GCC 12 has no <format>).
template <typename... Args>
std::string formatText(const char* pattern, Args... args)
{
    const int n = std::snprintf(nullptr, 0, pattern, args...);
    if (n <= 0)
        return {};
    std::string out(static_cast<std::size_t>(n) + 1, '\0');
    std::snprintf(out.data(), out.size(), pattern, args...);
    out.resize(static_cast<std::size_t>(n));
    return out;
}

} // namespace hc::model
