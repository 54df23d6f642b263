#include "io/vtu_xml.hpp"

#include <algorithm>
#include <cstdint>

#include "dmo/error.hpp"
#include "io/surface_blocks.hpp"

namespace dmo::io::vtu {

const std::string* XmlElement::attribute(std::string_view key) const {
    for (const auto& [k, v] : attributes)
        if (k == key) return &v;
    return nullptr;
}

const XmlElement* XmlElement::child(std::string_view key) const {
    for (const XmlElement& c : children)
        if (c.name == key) return &c;
    return nullptr;
}

int line_of(std::string_view document, std::size_t offset) {
    offset = std::min(offset, document.size());
    return 1 + static_cast<int>(std::count(document.begin(), document.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

namespace {

constexpr int kMaxDepth = 32;  // VTK files nest 5 levels deep

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class Parser {
public:
    Parser(std::string_view doc, const std::string& path) : doc_(doc), path_(path) {}

    XmlElement document() {
        if (doc_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;  // UTF-8 byte order mark
        skip_misc();
        if (!starts_with("<")) fail("not an XML file (expected '<')");
        XmlElement root = element(0);
        return root;
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(path_ + ":" + std::to_string(line_of(doc_, pos_)) + ": " + message);
    }

    bool starts_with(std::string_view s) const { return doc_.compare(pos_, s.size(), s) == 0; }

    void skip_space() {
        while (pos_ < doc_.size() && is_space(doc_[pos_])) ++pos_;
    }

    void skip_past(std::string_view terminator, const char* what) {
        const std::size_t end = doc_.find(terminator, pos_);
        if (end == std::string_view::npos) fail(std::string("unterminated ") + what);
        pos_ = end + terminator.size();
    }

    // Skips whitespace, comments, processing instructions and declarations.
    void skip_misc() {
        for (;;) {
            skip_space();
            if (starts_with("<?")) skip_past("?>", "processing instruction");
            else if (starts_with("<!--")) skip_past("-->", "comment");
            else if (starts_with("<!")) skip_past(">", "declaration");
            else return;
        }
    }

    std::string_view name() {
        const std::size_t start = pos_;
        while (pos_ < doc_.size() && !is_space(doc_[pos_]) && doc_[pos_] != '/' && doc_[pos_] != '>' &&
               doc_[pos_] != '=' && doc_[pos_] != '<')
            ++pos_;
        if (pos_ == start) fail("expected a name");
        return doc_.substr(start, pos_ - start);
    }

    std::string decode_entities(std::string_view raw) const {
        std::string out;
        out.reserve(raw.size());
        for (std::size_t i = 0; i < raw.size(); ++i) {
            if (raw[i] != '&') {
                out += raw[i];
                continue;
            }
            const std::size_t semi = raw.find(';', i);
            if (semi == std::string_view::npos) fail("unterminated entity in an attribute value");
            const std::string_view entity = raw.substr(i + 1, semi - i - 1);
            if (entity == "lt") out += '<';
            else if (entity == "gt") out += '>';
            else if (entity == "amp") out += '&';
            else if (entity == "quot") out += '"';
            else if (entity == "apos") out += '\'';
            else if (entity.size() > 1 && entity[0] == '#') {
                const bool hex = entity[1] == 'x' || entity[1] == 'X';
                std::uint32_t code = 0;
                for (char c : entity.substr(hex ? 2 : 1)) {
                    const int digit = (c >= '0' && c <= '9')             ? c - '0'
                                      : (hex && c >= 'a' && c <= 'f')   ? c - 'a' + 10
                                      : (hex && c >= 'A' && c <= 'F')   ? c - 'A' + 10
                                                                        : -1;
                    if (digit < 0 || code > 0x10FFFF) fail("invalid character reference");
                    code = code * (hex ? 16u : 10u) + static_cast<std::uint32_t>(digit);
                }
                // Names in VTK files are ASCII; other characters are kept as '?'.
                out += code < 128 ? static_cast<char>(code) : '?';
            } else {
                fail("unknown entity '&" + surface::excerpt(entity) + ";'");
            }
            i = semi;
        }
        return out;
    }

    void attributes(XmlElement& e) {
        for (;;) {
            skip_space();
            if (pos_ >= doc_.size()) fail("unexpected end of file in a start tag");
            if (doc_[pos_] == '/' || doc_[pos_] == '>') return;
            const std::string_view key = name();
            skip_space();
            if (!starts_with("=")) fail("expected '=' after attribute '" + surface::excerpt(key) + "'");
            ++pos_;
            skip_space();
            if (pos_ >= doc_.size() || (doc_[pos_] != '"' && doc_[pos_] != '\'')) fail("expected a quoted attribute value");
            const char quote = doc_[pos_++];
            const std::size_t end = doc_.find(quote, pos_);
            if (end == std::string_view::npos) fail("unterminated attribute value");
            e.attributes.emplace_back(key, decode_entities(doc_.substr(pos_, end - pos_)));
            pos_ = end + 1;
        }
    }

    // Appended data is raw bytes after a '_' marker; its end is the last
    // closing tag in the file, since the bytes themselves may contain '<'.
    void appended_content(XmlElement& e) {
        const std::string_view close = "</AppendedData>";
        const std::size_t end = doc_.rfind(close);
        if (end == std::string_view::npos || end < pos_) fail("unterminated <AppendedData>");
        const std::size_t marker = doc_.find('_', pos_);
        if (marker == std::string_view::npos || marker >= end) fail("<AppendedData> has no '_' marker");
        e.content_offset = marker + 1;
        e.content = doc_.substr(marker + 1, end - marker - 1);
        pos_ = end + close.size();
    }

    XmlElement element(int depth) {
        if (depth > kMaxDepth) fail("XML elements nested too deeply");
        ++pos_;  // '<'
        XmlElement e;
        e.name = name();
        attributes(e);
        if (starts_with("/>")) {
            pos_ += 2;
            e.content_offset = pos_;
            return e;
        }
        if (!starts_with(">")) fail("expected '>' or '/>' in <" + surface::excerpt(e.name) + ">");
        ++pos_;
        if (e.name == "AppendedData") {
            appended_content(e);
            return e;
        }
        e.content_offset = pos_;
        for (;;) {
            const std::size_t next = doc_.find('<', pos_);
            if (next == std::string_view::npos) {
                pos_ = doc_.size();
                fail("unexpected end of file inside <" + surface::excerpt(e.name) + ">");
            }
            pos_ = next;
            if (starts_with("</")) {
                e.content = doc_.substr(e.content_offset, pos_ - e.content_offset);
                pos_ += 2;
                const std::string_view closing = name();
                if (closing != e.name)
                    fail("closing tag </" + surface::excerpt(closing) + "> does not match <" +
                         surface::excerpt(e.name) + ">");
                skip_space();
                if (!starts_with(">")) fail("expected '>'");
                ++pos_;
                return e;
            }
            if (starts_with("<!--")) skip_past("-->", "comment");
            else if (starts_with("<![CDATA[")) skip_past("]]>", "CDATA section");
            else if (starts_with("<?")) skip_past("?>", "processing instruction");
            else e.children.push_back(element(depth + 1));
        }
    }

    std::string_view doc_;
    const std::string& path_;
    std::size_t pos_ = 0;
};

}  // namespace

XmlElement parse_xml(std::string_view document, const std::string& path) { return Parser(document, path).document(); }

}  // namespace dmo::io::vtu
