// capillary/core/error.h — the one exception type of the library.
//
//   CAPILLARY_REQUIRE(dx > 0, "domain.dx", fmt::format("must be > 0, got {}", dx));
//
// Library code never terminates the program: it throws capillary::Error carrying what
// went wrong, where (a file, a scene key, a mesh element, a solver), and the offending
// value in the message. Drivers catch it in main() and exit non-zero with the message.
#pragma once

#include <stdexcept>
#include <string>

namespace capillary {

class Error : public std::runtime_error {
public:
    Error(std::string where, const std::string& what)
        : std::runtime_error(where.empty() ? what : where + ": " + what),
          where_(std::move(where)) {}
    const std::string& where() const { return where_; }

private:
    std::string where_;
};

}  // namespace capillary

// Always-on check for bad input (not compiled out in Release).
#define CAPILLARY_REQUIRE(cond, where, what)                    \
    do {                                                        \
        if (!(cond)) throw ::capillary::Error((where), (what)); \
    } while (0)
