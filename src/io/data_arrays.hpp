#pragma once
// Reading and writing the values of data arrays (Mesh::point_data and
// Mesh::cell_data) exactly in their recorded type, as text or binary, for the
// VTK, VTU and Gmsh readers and writers.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "dmo/mesh.hpp"
#include "io/surface_binary.hpp"
#include "io/text_scanner.hpp"

namespace dmo::io::data {

/// Mesh::passthrough key of a note "cell array 'name' (type String)" for an
/// array a reader could not keep; every output leaves it out.
inline constexpr const char* kUnread = "dmo:unread";

/// An empty array with room for `values` values.
DataArray make(std::string name, int components, ValueType type, std::size_t values = 0);

/// Appends one value of the array's type read from binary data (exact).
void read_binary(DataArray& a, surface::ByteReader& reader);
/// Appends one value read from a text token: integers must fit the type;
/// reals may be nan or inf; Float32 values are rounded to float, as the
/// binary form would hold them.
void read_text(DataArray& a, TextScanner& scanner);

/// Value i as text: integers in decimal, Float32 in the shortest text that
/// reads back to the same float, Float64 in the shortest round-trip form.
void append_text(std::string& out, const DataArray& a, std::size_t i);
/// Value i as the bytes of the array's type in the given byte order.
void append_binary(std::string& out, const DataArray& a, std::size_t i, bool big_endian);

/// Appends `tuples` tuples of 0 (integers) or NaN (reals).
void append_fill(DataArray& a, std::size_t tuples);
/// Appends the tuples of `from` (same components) to `to`, converted to `to`'s kind of values.
void append_tuples(DataArray& to, const DataArray& from);
/// The array whose tuple j is tuple source[j] of `a`.
DataArray pick_tuples(const DataArray& a, const std::vector<std::size_t>& source);

/// The values as doubles (for the reference pick of single-component arrays).
std::vector<double> as_doubles(const DataArray& a);
/// True when `a` is a single-component integer array equal to `values`.
bool holds(const DataArray& a, const std::vector<std::int32_t>& values);

}  // namespace dmo::io::data
