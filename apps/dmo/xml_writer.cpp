#include "xml_writer.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <fmt/format.h>

namespace dmo::cli {
namespace {

// Length of the valid UTF-8 sequence starting at text[i], or 0.
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char c = byte(i);
    const std::size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 0;
    if (n == 0 || c > 0xF4 || i + n > text.size()) return 0;
    for (std::size_t k = 1; k < n; ++k)
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
    // Overlong forms, surrogates and code points above U+10FFFF.
    if (n == 3 && c == 0xE0 && byte(i + 1) < 0xA0) return 0;
    if (n == 3 && c == 0xED && byte(i + 1) >= 0xA0) return 0;
    if (n == 4 && c == 0xF0 && byte(i + 1) < 0x90) return 0;
    if (n == 4 && c == 0xF4 && byte(i + 1) >= 0x90) return 0;
    return n;
}

}  // namespace

std::string xml_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x80) {
            const std::size_t n = utf8_length(text, i);
            if (n == 0) {
                out += "\xEF\xBF\xBD";
                ++i;
            } else {
                out.append(text.substr(i, n));
                i += n;
            }
            continue;
        }
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                if (c < 0x20 && c != '\t' && c != '\n' && c != '\r')
                    out += "\xEF\xBF\xBD";
                else
                    out += static_cast<char>(c);
        }
        ++i;
    }
    return out;
}

void XmlWriter::start_tag(std::string_view name, Attributes attributes) {
    out_ += '<';
    out_ += name;
    for (const auto& [key, value] : attributes) {
        out_ += ' ';
        out_ += key;
        out_ += "=\"";
        out_ += xml_escape(value);
        out_ += '"';
    }
}

XmlWriter& XmlWriter::open(std::string_view name, Attributes attributes) {
    start_tag(name, attributes);
    out_ += ">\n";
    open_.emplace_back(name);
    return *this;
}

XmlWriter& XmlWriter::leaf(std::string_view name, Attributes attributes, std::string_view content) {
    start_tag(name, attributes);
    if (content.empty()) {
        out_ += "/>\n";
    } else {
        out_ += '>';
        out_ += xml_escape(content);
        out_ += "</";
        out_ += name;
        out_ += ">\n";
    }
    return *this;
}

XmlWriter& XmlWriter::text(std::string_view content) {
    out_ += xml_escape(content);
    return *this;
}

XmlWriter& XmlWriter::close() {
    if (open_.empty()) throw std::logic_error("XmlWriter::close: no open element");
    out_ += "</" + open_.back() + ">\n";
    open_.pop_back();
    return *this;
}

const std::string& XmlWriter::str() const {
    if (!open_.empty()) throw std::logic_error("XmlWriter::str: <" + open_.back() + "> is still open");
    return out_;
}

std::string coord(double value) {
    if (!std::isfinite(value)) return "0";
    const double rounded = std::round(value * 10.0) / 10.0;
    if (rounded == 0.0) return "0";
    return rounded == std::round(rounded) ? fmt::format("{:.0f}", rounded) : fmt::format("{:.1f}", rounded);
}

}  // namespace dmo::cli
