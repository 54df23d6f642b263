#pragma once
// Encodings of binary VTU data: base64 and zlib (when dmo is built with zlib).
#include <cstddef>
#include <string>
#include <string_view>

namespace dmo::io::vtu {

/// Decodes base64 text, skipping whitespace, and returns at most `max_bytes`
/// bytes. Padding ('=') ends a block and decoding goes on with the next one:
/// VTK writes an array's header and its data as separately padded blocks,
/// meshio writes them as one; both decode to the same bytes this way.
/// Throws InputError naming `path` on a character outside the alphabet.
std::string base64_decode(std::string_view text, std::size_t max_bytes, const std::string& path);

/// Standard base64 with padding.
std::string base64_encode(std::string_view bytes);

/// True when zlib support was compiled in (DMO_HAVE_ZLIB).
bool have_zlib();

/// Inflates one zlib stream into exactly `size` bytes at `out`. Throws
/// InputError when the data is corrupt or inflates to another size, or when
/// dmo was built without zlib.
void zlib_inflate(std::string_view compressed, char* out, std::size_t size, const std::string& path);

/// Compresses `bytes` into one zlib stream (fast level). Only called when have_zlib().
std::string zlib_deflate(std::string_view bytes);

}  // namespace dmo::io::vtu
