// mSPH: errors that name where they come from.
// A user error names file, line and key; a code error its source location.
#pragma once

#include <source_location>
#include <stdexcept>
#include <string>

namespace msph {

//- Thrown for every user error; what() is the full message, whose first line
//  reads "file:line: key: what was wrong".
class FatalError : public std::runtime_error {
public:
    explicit FatalError(const std::string& message) : std::runtime_error(message) {}
};

//- User error located in an input file.
[[noreturn]] void fatalInput(const std::string& file, int line, const std::string& key,
                             const std::string& message);

//- Programming error: the code's own file and line.
[[noreturn]] void fatalCode(const std::string& message,
                            std::source_location where = std::source_location::current());

}  // namespace msph
