#include "io/surface_binary.hpp"

#include <limits>

#include "io/text_scanner.hpp"

namespace dmo::io::surface {

std::size_t num_size(NumType type) {
    switch (type) {
        case NumType::Int8:
        case NumType::UInt8: return 1;
        case NumType::Int16:
        case NumType::UInt16: return 2;
        case NumType::Int32:
        case NumType::UInt32:
        case NumType::Float32: return 4;
        case NumType::Int64:
        case NumType::UInt64:
        case NumType::Float64: return 8;
    }
    return 1;
}

bool num_is_integer(NumType type) { return type != NumType::Float32 && type != NumType::Float64; }

const char* num_name(NumType type) {
    switch (type) {
        case NumType::Int8: return "int8";
        case NumType::UInt8: return "uint8";
        case NumType::Int16: return "int16";
        case NumType::UInt16: return "uint16";
        case NumType::Int32: return "int32";
        case NumType::UInt32: return "uint32";
        case NumType::Int64: return "int64";
        case NumType::UInt64: return "uint64";
        case NumType::Float32: return "float32";
        case NumType::Float64: return "float64";
    }
    return "?";
}

void ByteReader::require(std::size_t bytes, const char* what) const {
    if (bytes > remaining())
        fail("unexpected end of data reading " + std::string(what) + " (byte offset " + std::to_string(pos_) + ", " +
             std::to_string(bytes) + " bytes needed, " + std::to_string(remaining()) + " left)");
}

void ByteReader::fail(const std::string& message) const { fail_file(path_, message); }

double ByteReader::read_real(NumType type, const char* what) {
    switch (type) {
        case NumType::Float32: return static_cast<double>(read<float>(what));
        case NumType::Float64: return read<double>(what);
        case NumType::UInt64: return static_cast<double>(read<std::uint64_t>(what));
        default: return static_cast<double>(read_integer(type, what));
    }
}

std::int64_t ByteReader::read_integer(NumType type, const char* what) {
    switch (type) {
        case NumType::Int8: return read<std::int8_t>(what);
        case NumType::UInt8: return read<std::uint8_t>(what);
        case NumType::Int16: return read<std::int16_t>(what);
        case NumType::UInt16: return read<std::uint16_t>(what);
        case NumType::Int32: return read<std::int32_t>(what);
        case NumType::UInt32: return read<std::uint32_t>(what);
        case NumType::Int64: return read<std::int64_t>(what);
        case NumType::UInt64: {
            const std::uint64_t value = read<std::uint64_t>(what);
            if (value > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
                fail(std::string(what) + " " + std::to_string(value) + " is too large");
            return static_cast<std::int64_t>(value);
        }
        case NumType::Float32:
        case NumType::Float64: break;
    }
    fail(std::string(what) + " must have an integer type, not " + num_name(type));
}

}  // namespace dmo::io::surface
