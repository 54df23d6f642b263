#include "io/text_scanner.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace dmo::io {

TextScanner::TextScanner(std::string_view data, std::string path, char comment)
    : data_(data), path_(std::move(path)), comment_(comment) {}

bool TextScanner::skip_space() {
    while (pos_ < data_.size()) {
        const char c = data_[pos_];
        if (c == '\n') {
            ++line_;
            ++pos_;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++pos_;
        } else if (comment_ != '\0' && c == comment_) {
            while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
        } else {
            return true;
        }
    }
    return false;
}

bool TextScanner::at_end() { return !skip_space(); }

std::string_view TextScanner::next_token() {
    if (!skip_space()) return {};
    const std::size_t start = pos_;
    while (pos_ < data_.size()) {
        const char c = data_[pos_];
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
        if (comment_ != '\0' && c == comment_) break;
        ++pos_;
    }
    return data_.substr(start, pos_ - start);
}

std::string_view TextScanner::expect_token(const char* what) {
    const std::string_view token = next_token();
    if (token.empty()) fail(std::string("unexpected end of file, expected ") + what);
    return token;
}

std::string_view TextScanner::rest_of_line() {
    const std::size_t start = pos_;
    while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
    std::string_view line = data_.substr(start, pos_ - start);
    if (pos_ < data_.size()) {
        ++pos_;
        ++line_;
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

double TextScanner::read_double(const char* what) {
    const std::string_view token = expect_token(what);
    double value = 0.0;
    const char* first = token.data();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size())
        fail("expected " + std::string(what) + ", found '" + std::string(token.substr(0, 40)) + "'");
    if (!std::isfinite(value)) fail(std::string(what) + " is not finite ('" + std::string(token) + "')");
    return value;
}

std::int64_t TextScanner::read_int(const char* what) {
    const std::string_view token = expect_token(what);
    std::int64_t value = 0;
    const char* first = token.data();
    if (*first == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size())
        fail("expected " + std::string(what) + " (an integer), found '" + std::string(token.substr(0, 40)) + "'");
    return value;
}

std::int64_t TextScanner::read_int_in(const char* what, std::int64_t lo, std::int64_t hi) {
    const std::int64_t value = read_int(what);
    if (value < lo || value > hi)
        fail(std::string(what) + " " + std::to_string(value) + " out of range [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]");
    return value;
}

void TextScanner::fail(const std::string& message) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": " + message);
}

void fail_file(const std::string& path, const std::string& message) { throw InputError(path + ": " + message); }

std::string format_double(double value) {
    char buffer[64];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, ptr);
}

}  // namespace dmo::io
