#pragma once
// A whitespace tokenizer over an in-memory file that tracks line numbers, so
// every parse error names the file, the line and what was expected.
#include <cstdint>
#include <string>
#include <string_view>

#include "dmo/error.hpp"

namespace dmo::io {

class TextScanner {
public:
    /// `comment` starts a comment that runs to the end of the line ('\0' for none).
    TextScanner(std::string_view data, std::string path, char comment = '#');

    /// Next whitespace-separated token; empty at end of input.
    std::string_view next_token();
    /// Next token; throws "unexpected end of file, expected <what>" at end.
    std::string_view expect_token(const char* what);
    /// The rest of the current line (without the newline), advancing past it.
    std::string_view rest_of_line();
    /// Skips whitespace and comments; true when input remains.
    bool skip_space();
    bool at_end();

    double read_double(const char* what);          ///< finite numbers only
    std::int64_t read_int(const char* what);
    /// Reads a 64-bit integer and checks `lo <= value <= hi`.
    std::int64_t read_int_in(const char* what, std::int64_t lo, std::int64_t hi);

    int line() const { return line_; }
    std::size_t offset() const { return pos_; }
    void seek(std::size_t offset, int line) { pos_ = offset; line_ = line; }
    const std::string& path() const { return path_; }

    /// Throws InputError "<path>:<line>: <message>".
    [[noreturn]] void fail(const std::string& message) const;

private:
    std::string_view data_;
    std::string path_;
    char comment_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

/// Throws InputError "<path>: <message>" (no line: binary data or a whole-file problem).
[[noreturn]] void fail_file(const std::string& path, const std::string& message);

/// Shortest decimal text that reads back to exactly the same double.
std::string format_double(double value);

}  // namespace dmo::io
