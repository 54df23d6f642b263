#pragma once
// Bounds-checked reading and endian-aware writing of binary numbers, for the
// binary variants of PLY, STL, legacy VTK and VTU. Every read checks the
// remaining size first, so truncated or lying files give an InputError.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

#include "dmo/mesh.hpp"

namespace dmo::io::surface {

/// The numeric types that PLY, VTK and VTU files declare (the mesh model's
/// ValueType, so a data array records the type read).
using NumType = ValueType;

std::size_t num_size(NumType type);
bool num_is_integer(NumType type);
const char* num_name(NumType type);

class ByteReader {
public:
    ByteReader(std::string_view data, std::size_t offset, bool big_endian, const std::string& path)
        : data_(data), pos_(offset), big_endian_(big_endian), path_(path) {}

    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return pos_ <= data_.size() ? data_.size() - pos_ : 0; }
    /// True when `count` values of `size` bytes fit in the remaining data (overflow-safe).
    bool can_hold(std::uint64_t count, std::size_t size) const { return size == 0 || count <= remaining() / size; }

    /// Fails with "unexpected end of data (<what>)" unless `bytes` remain.
    void require(std::size_t bytes, const char* what) const;
    void skip(std::size_t bytes, const char* what) {
        require(bytes, what);
        pos_ += bytes;
    }

    /// Reads one value of `type` converted to double (exact for all but 64-bit integers > 2^53).
    double read_real(NumType type, const char* what);
    /// Reads one value of an integer `type`; UInt64 values above INT64_MAX fail.
    std::int64_t read_integer(NumType type, const char* what);

    template <class T>
    T read(const char* what) {
        require(sizeof(T), what);
        T value;
        std::memcpy(&value, data_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return swap_if_needed(value);
    }

    [[noreturn]] void fail(const std::string& message) const;

private:
    template <class T>
    T swap_if_needed(T value) const;

    std::string_view data_;
    std::size_t pos_;
    bool big_endian_;
    const std::string& path_;
};

/// The bytes of `value` in the requested byte order (reversed when that is
/// not the machine's): what a writer stores, and, applied to the bytes read, the value.
template <class T>
std::array<char, sizeof(T)> ordered_bytes(T value, bool big_endian) {
    std::array<char, sizeof(T)> bytes;
    std::memcpy(bytes.data(), &value, sizeof(T));
    if (big_endian != (std::endian::native == std::endian::big)) std::reverse(bytes.begin(), bytes.end());
    return bytes;
}

template <class T>
T ByteReader::swap_if_needed(T value) const {
    const auto bytes = ordered_bytes(value, big_endian_);
    std::memcpy(&value, bytes.data(), sizeof(T));
    return value;
}

/// Writes the bytes of `value` in the requested byte order.
template <class T>
void put_binary(std::ostream& out, T value, bool big_endian) {
    out.write(ordered_bytes(value, big_endian).data(), sizeof(T));
}

/// Appends the bytes of `value` (little-endian) to a byte string.
template <class T>
void append_le(std::string& buffer, T value) {
    buffer.append(ordered_bytes(value, false).data(), sizeof(T));
}

}  // namespace dmo::io::surface
