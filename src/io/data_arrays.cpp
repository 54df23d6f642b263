#include "io/data_arrays.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace dmo::io::data {
namespace {

// The range of an integer type, as int64 (UInt64: the whole uint64 range is
// accepted in text and wrapped, like the binary form).
bool fits(ValueType type, std::int64_t v) {
    switch (type) {
        case ValueType::Int8: return v >= INT8_MIN && v <= INT8_MAX;
        case ValueType::UInt8: return v >= 0 && v <= UINT8_MAX;
        case ValueType::Int16: return v >= INT16_MIN && v <= INT16_MAX;
        case ValueType::UInt16: return v >= 0 && v <= UINT16_MAX;
        case ValueType::Int32: return v >= INT32_MIN && v <= INT32_MAX;
        case ValueType::UInt32: return v >= 0 && v <= UINT32_MAX;
        default: return true;
    }
}

template <class T>
void put(std::string& out, T value, bool big_endian) {
    out.append(surface::ordered_bytes(value, big_endian).data(), sizeof(T));
}

template <class T>
void put_text(std::string& out, T value) {
    char text[40];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, value);
    out.append(text, static_cast<std::size_t>(end - text));
}

// A real as an integer of another piece's integer array: truncated; 0 where
// it has no integer value (NaN, out of range).
std::int64_t to_integer(double v) {
    constexpr double kLimit = 9.2e18;
    return std::isfinite(v) && std::abs(v) < kLimit ? static_cast<std::int64_t>(v) : 0;
}

}  // namespace

DataArray make(std::string name, int components, ValueType type, std::size_t values) {
    DataArray a;
    a.name = std::move(name);
    a.components = components;
    a.type = type;
    if (is_integer(type))
        a.integers.reserve(values);
    else
        a.reals.reserve(values);
    return a;
}

void read_binary(DataArray& a, surface::ByteReader& r) {
    constexpr const char* what = "data value";
    switch (a.type) {
        case ValueType::Int8: a.integers.push_back(r.read<std::int8_t>(what)); break;
        case ValueType::UInt8: a.integers.push_back(r.read<std::uint8_t>(what)); break;
        case ValueType::Int16: a.integers.push_back(r.read<std::int16_t>(what)); break;
        case ValueType::UInt16: a.integers.push_back(r.read<std::uint16_t>(what)); break;
        case ValueType::Int32: a.integers.push_back(r.read<std::int32_t>(what)); break;
        case ValueType::UInt32: a.integers.push_back(r.read<std::uint32_t>(what)); break;
        case ValueType::Int64: a.integers.push_back(r.read<std::int64_t>(what)); break;
        case ValueType::UInt64: a.integers.push_back(static_cast<std::int64_t>(r.read<std::uint64_t>(what))); break;
        case ValueType::Float32: a.reals.push_back(static_cast<double>(r.read<float>(what))); break;
        case ValueType::Float64: a.reals.push_back(r.read<double>(what)); break;
    }
}

void read_text(DataArray& a, TextScanner& sc) {
    std::string_view t = sc.expect_token("data value");
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);
    const char* end = t.data() + t.size();
    if (is_integer(a.type)) {
        std::int64_t v = 0;
        std::from_chars_result r{};
        if (a.type == ValueType::UInt64) {
            std::uint64_t u = 0;
            r = std::from_chars(t.data(), end, u);
            v = static_cast<std::int64_t>(u);
        } else {
            r = std::from_chars(t.data(), end, v);
        }
        if (r.ec != std::errc() || r.ptr != end || !fits(a.type, v))
            sc.fail("array '" + a.name + "': invalid " + value_type_name(a.type) + " value '" +
                    std::string(t.substr(0, 40)) + "'");
        a.integers.push_back(v);
        return;
    }
    double v = 0;
    const auto r = std::from_chars(t.data(), end, v);
    if (r.ec == std::errc::result_out_of_range) {
        v = t[0] == '-' ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    } else if (r.ec != std::errc() || r.ptr != end) {
        sc.fail("array '" + a.name + "': invalid number '" + std::string(t.substr(0, 40)) + "'");
    }
    a.reals.push_back(a.type == ValueType::Float32 ? static_cast<double>(static_cast<float>(v)) : v);
}

void append_text(std::string& out, const DataArray& a, std::size_t i) {
    switch (a.type) {
        case ValueType::UInt64: put_text(out, static_cast<std::uint64_t>(a.integers[i])); break;
        case ValueType::Float32: put_text(out, static_cast<float>(a.reals[i])); break;
        case ValueType::Float64: put_text(out, a.reals[i]); break;
        default: put_text(out, a.integers[i]);
    }
}

void append_binary(std::string& out, const DataArray& a, std::size_t i, bool big) {
    switch (a.type) {
        case ValueType::Int8: put(out, static_cast<std::int8_t>(a.integers[i]), big); break;
        case ValueType::UInt8: put(out, static_cast<std::uint8_t>(a.integers[i]), big); break;
        case ValueType::Int16: put(out, static_cast<std::int16_t>(a.integers[i]), big); break;
        case ValueType::UInt16: put(out, static_cast<std::uint16_t>(a.integers[i]), big); break;
        case ValueType::Int32: put(out, static_cast<std::int32_t>(a.integers[i]), big); break;
        case ValueType::UInt32: put(out, static_cast<std::uint32_t>(a.integers[i]), big); break;
        case ValueType::Int64: put(out, a.integers[i], big); break;
        case ValueType::UInt64: put(out, static_cast<std::uint64_t>(a.integers[i]), big); break;
        case ValueType::Float32: put(out, static_cast<float>(a.reals[i]), big); break;
        case ValueType::Float64: put(out, a.reals[i], big); break;
    }
}

void append_fill(DataArray& a, std::size_t tuples) {
    const std::size_t n = tuples * static_cast<std::size_t>(a.components);
    if (is_integer(a.type))
        a.integers.insert(a.integers.end(), n, 0);
    else
        a.reals.insert(a.reals.end(), n, std::numeric_limits<double>::quiet_NaN());
}

void append_tuples(DataArray& to, const DataArray& from) {
    for (std::size_t i = 0; i < from.value_count(); ++i) {
        if (is_integer(to.type))
            to.integers.push_back(is_integer(from.type) ? from.integers[i] : to_integer(from.reals[i]));
        else
            to.reals.push_back(from.value(i));
    }
}

DataArray pick_tuples(const DataArray& a, const std::vector<std::size_t>& source) {
    const auto k = static_cast<std::size_t>(a.components);
    DataArray out = make(a.name, a.components, a.type, source.size() * k);
    for (std::size_t t : source)
        for (std::size_t c = 0; c < k; ++c) {
            if (is_integer(a.type))
                out.integers.push_back(a.integers[t * k + c]);
            else
                out.reals.push_back(a.reals[t * k + c]);
        }
    return out;
}

std::vector<double> as_doubles(const DataArray& a) {
    std::vector<double> out(a.value_count());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = a.value(i);
    return out;
}

bool holds(const DataArray& a, const std::vector<std::int32_t>& values) {
    if (a.components != 1 || !is_integer(a.type) || a.integers.size() != values.size()) return false;
    for (std::size_t i = 0; i < values.size(); ++i)
        if (a.integers[i] != values[i]) return false;
    return true;
}

}  // namespace dmo::io::data
