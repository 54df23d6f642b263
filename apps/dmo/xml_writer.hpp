#pragma once
// A small writer of XML text (the plots' SVG): elements, attributes and text,
// every name and value escaped, every element closed in order.
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dmo::cli {

/// `text` with &, <, >, " and ' replaced by entities; characters XML 1.0
/// does not allow (control characters but tab, newline, carriage return)
/// and invalid UTF-8 become U+FFFD.
std::string xml_escape(std::string_view text);

class XmlWriter {
public:
    using Attributes = std::initializer_list<std::pair<std::string_view, std::string>>;

    /// Opens <name attributes...>; the element stays open until close().
    XmlWriter& open(std::string_view name, Attributes attributes = {});
    /// Writes <name attributes.../> (or <name ...>text</name> when text is given).
    XmlWriter& leaf(std::string_view name, Attributes attributes = {}, std::string_view text = {});
    /// Escaped character data inside the open element.
    XmlWriter& text(std::string_view text);
    /// Closes the innermost open element.
    XmlWriter& close();
    /// The document so far; every element must be closed.
    const std::string& str() const;

private:
    void start_tag(std::string_view name, Attributes attributes);
    std::string out_;
    std::vector<std::string> open_;
};

/// A number for an SVG coordinate or length: at most one decimal, no "-0".
std::string coord(double value);

}  // namespace dmo::cli
