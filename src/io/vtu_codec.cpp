#include "io/vtu_codec.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

#include "dmo/error.hpp"
#include "io/text_scanner.hpp"

#ifdef DMO_HAVE_ZLIB
#include <zlib.h>
#endif

namespace dmo::io::vtu {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

constexpr std::array<std::int8_t, 256> make_table() {
    std::array<std::int8_t, 256> table{};
    for (auto& v : table) v = -1;
    for (int i = 0; i < 64; ++i) table[static_cast<unsigned char>(kAlphabet[i])] = static_cast<std::int8_t>(i);
    return table;
}

constexpr std::array<std::int8_t, 256> kTable = make_table();

}  // namespace

std::string base64_decode(std::string_view text, std::size_t max_bytes, const std::string& path) {
    std::string out;
    out.reserve(std::min(max_bytes, text.size() / 4 * 3 + 3));
    std::uint32_t quantum = 0;
    int sextets = 0;
    // Emits the bytes of a quantum of `sextets` (2, 3 or 4) characters.
    auto flush = [&](int count) {
        const std::uint32_t bits = quantum << (6 * (4 - count));
        const char bytes[3] = {static_cast<char>((bits >> 16) & 0xFF), static_cast<char>((bits >> 8) & 0xFF),
                               static_cast<char>(bits & 0xFF)};
        out.append(bytes, static_cast<std::size_t>(count - 1));
        quantum = 0;
        sextets = 0;
    };
    for (std::size_t i = 0; i < text.size() && out.size() < max_bytes; ++i) {
        const char c = text[i];
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
        if (c == '=') {
            if (sextets == 1) fail_file(path, "invalid base64 padding");
            if (sextets >= 2) flush(sextets);
            continue;  // further '=' of the same padding
        }
        const std::int8_t value = kTable[static_cast<unsigned char>(c)];
        if (value < 0) fail_file(path, "invalid character in base64 data (byte value " +
                                           std::to_string(static_cast<unsigned char>(c)) + ")");
        quantum = (quantum << 6) | static_cast<std::uint32_t>(value);
        if (++sextets == 4) flush(4);
    }
    if (sextets >= 2 && out.size() < max_bytes) flush(sextets);  // unpadded end
    if (out.size() > max_bytes) out.resize(max_bytes);
    return out;
}

std::string base64_encode(std::string_view bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
                                static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
                                static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
        for (int s = 18; s >= 0; s -= 6) out += kAlphabet[(v >> s) & 63];
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
        if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
        out += kAlphabet[(v >> 18) & 63];
        out += kAlphabet[(v >> 12) & 63];
        out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

bool have_zlib() {
#ifdef DMO_HAVE_ZLIB
    return true;
#else
    return false;
#endif
}

void zlib_inflate(std::string_view compressed, char* out, std::size_t size, const std::string& path) {
#ifdef DMO_HAVE_ZLIB
    if (compressed.size() > std::numeric_limits<uLong>::max() || size > std::numeric_limits<uLongf>::max())
        fail_file(path, "compressed block too large");
    uLongf produced = static_cast<uLongf>(size);
    const int rc = uncompress(reinterpret_cast<Bytef*>(out), &produced,
                              reinterpret_cast<const Bytef*>(compressed.data()), static_cast<uLong>(compressed.size()));
    if (rc != Z_OK || produced != size)
        fail_file(path, "corrupt zlib-compressed data (" + std::string(rc == Z_OK ? "wrong size" : zError(rc)) + ")");
#else
    (void)compressed;
    (void)out;
    (void)size;
    fail_file(path, "zlib-compressed VTU data needs dmo built with zlib");
#endif
}

std::string zlib_deflate(std::string_view bytes) {
#ifdef DMO_HAVE_ZLIB
    uLongf size = compressBound(static_cast<uLong>(bytes.size()));
    std::string out(static_cast<std::size_t>(size), '\0');
    const int rc = compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(bytes.data()),
                             static_cast<uLong>(bytes.size()), Z_BEST_SPEED);
    if (rc != Z_OK) throw OutputError(std::string("zlib compression failed (") + zError(rc) + ")");
    out.resize(static_cast<std::size_t>(size));
    return out;
#else
    (void)bytes;
    throw OutputError("zlib compression needs dmo built with zlib");
#endif
}

}  // namespace dmo::io::vtu
