#pragma once
// A small non-validating XML parser, just enough for VTK XML files: elements,
// attributes, comments, processing instructions, CDATA and a DOCTYPE. The
// content of <AppendedData> may be raw binary and is not parsed as XML.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dmo::io::vtu {

struct XmlElement {
    std::string_view name;
    std::vector<std::pair<std::string_view, std::string>> attributes;  ///< values with entities decoded
    /// The raw text between the start and the end tag (children included); for
    /// AppendedData, everything after the '_' marker up to the end tag.
    std::string_view content;
    std::size_t content_offset = 0;  ///< offset of `content` in the document
    std::vector<XmlElement> children;

    const std::string* attribute(std::string_view key) const;
    /// The first child named `key`, or null.
    const XmlElement* child(std::string_view key) const;
};

/// Parses the document and returns its root element. Throws InputError
/// "<path>:<line>: <problem>" on malformed markup (and on nesting deeper than
/// a VTK file ever needs, so garbage cannot exhaust the stack).
XmlElement parse_xml(std::string_view document, const std::string& path);

/// 1-based line number of `offset` in `document`.
int line_of(std::string_view document, std::size_t offset);

}  // namespace dmo::io::vtu
