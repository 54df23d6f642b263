#pragma once
// Buffered output for the writers: text with numbers formatted by
// std::to_chars (doubles in their shortest round-trip form, as format_double)
// and raw binary values, gathered in memory and written in large pieces. An
// std::ostream formats each value through its locale machinery, several times
// slower for the millions of numbers of a large mesh.
#include <charconv>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>

#include "io/surface_binary.hpp"

namespace dmo::io {

/// A double to write in its shortest round-trip form: `out << real(x)`.
struct Real {
    double value;
};
inline Real real(double value) { return {value}; }

class TextSink {
public:
    explicit TextSink(std::ostream& out) : out_(out) { buffer_.reserve(kChunk + 64); }
    ~TextSink() { flush(); }
    TextSink(const TextSink&) = delete;
    TextSink& operator=(const TextSink&) = delete;

    TextSink& operator<<(std::string_view text) {
        buffer_.append(text);
        maybe_flush();
        return *this;
    }
    TextSink& operator<<(const char* text) { return *this << std::string_view(text); }
    TextSink& operator<<(char c) {
        buffer_.push_back(c);
        maybe_flush();
        return *this;
    }
    /// Integers in decimal. Character types are excluded: an ostream prints
    /// those as characters, and a byte meant as a number must say so.
    template <class I>
        requires(std::is_integral_v<I> && !std::is_same_v<I, bool> && !std::is_same_v<I, char> &&
                 !std::is_same_v<I, signed char> && !std::is_same_v<I, unsigned char>)
    TextSink& operator<<(I value) {
        char text[24];
        const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
        return *this << std::string_view(text, static_cast<std::size_t>(end - text));
    }
    TextSink& operator<<(Real r) { return num(r.value); }
    /// A double in its shortest round-trip form.
    TextSink& num(double value) {
        char text[32];
        const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
        return *this << std::string_view(text, static_cast<std::size_t>(end - text));
    }
    /// A value's bytes in native order ...
    template <class T>
    void raw(T value) {
        buffer_.append(reinterpret_cast<const char*>(&value), sizeof(T));
        maybe_flush();
    }
    /// ... or in the byte order asked for.
    template <class T>
    void raw(T value, bool big_endian) {
        buffer_.append(surface::ordered_bytes(value, big_endian).data(), sizeof(T));
        maybe_flush();
    }
    void flush() {
        out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
        buffer_.clear();
    }

private:
    static constexpr std::size_t kChunk = std::size_t{1} << 20;
    void maybe_flush() {
        if (buffer_.size() >= kChunk) flush();
    }
    std::ostream& out_;
    std::string buffer_;
};

}  // namespace dmo::io
