// toonalgo/core/error.h — the one exception type of the library.
//
// Every failure the user can cause (bad file, bad parameter, inconsistent graph) is reported as
// toonalgo::Error with a one-line message that names the offending field or element. Front ends print
// it as "error: <message>" and exit non-zero.
#pragma once

#include <stdexcept>
#include <string>

namespace toonalgo {

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace toonalgo
