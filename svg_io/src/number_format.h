// Shortest decimal text that reads back to the same double (std::to_chars), and a strict parser.
#pragma once

#include <charconv>
#include <string>

namespace toonalgo::detail {

inline std::string formatNumber(double v)
{
    if (v == 0) return "0";  // also turns -0 into 0
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

inline void appendNumber(std::string& out, double v) { out += formatNumber(v); }

}  // namespace toonalgo::detail
