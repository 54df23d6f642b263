// Gmsh .msh reader: MSH 2.x and 4.1, ASCII and binary.
//
// The file is a sequence of "$Name ... $EndName" sections. Headers and the
// ASCII sections go through the TextScanner (so errors name the line); the
// payload of binary sections is read by BinaryCursor, whose errors name the
// byte offset. $NodeData, $ElementData and $ElementNodeData are kept (see
// gmsh_data.hpp); other unknown sections are skipped up to their "$End" marker.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <unordered_map>

#include "io/formats.hpp"
#include "io/data_arrays.hpp"
#include "io/gmsh_common.hpp"
#include "io/gmsh_data.hpp"
#include "io/reserve_more.hpp"
#include "io/text_scanner.hpp"

namespace dmo::io {
namespace {

using gmsh::Entities;
using gmsh::Entity;
using gmsh::NodeRun;

constexpr std::int64_t kMaxInt = std::numeric_limits<std::int32_t>::max();

template <class T>
T byteswapped(T value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    std::reverse(bytes, bytes + sizeof(T));
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

// Reads fixed-size binary values with bounds checks; optionally byte-swapped
// (a file written on a machine of the other endianness).
class BinaryCursor {
public:
    BinaryCursor(std::string_view data, std::size_t pos, const std::string& path, bool swap)
        : data_(data), path_(path), swap_(swap), pos_(pos) {}

    template <class T>
    T read(const char* what) {
        if (data_.size() - pos_ < sizeof(T)) fail(std::string("unexpected end of file, expected ") + what);
        T value;
        std::memcpy(&value, data_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return swap_ ? byteswapped(value) : value;
    }
    std::int32_t read_int(const char* what) { return read<std::int32_t>(what); }
    double read_double(const char* what) {
        const double v = read<double>(what);
        if (!std::isfinite(v)) fail(std::string(what) + " is not finite");
        return v;
    }
    /// A size_t of the file's width (4 or 8 bytes), checked against `hi`.
    std::uint64_t read_size(int width, const char* what, std::uint64_t hi) {
        const std::uint64_t v = width == 4 ? read<std::uint32_t>(what) : read<std::uint64_t>(what);
        if (v > hi) fail(std::string(what) + " " + std::to_string(v) + " is too large");
        return v;
    }
    /// Fails unless `count` items of `item_bytes` fit in the rest of the data.
    void need(std::uint64_t count, std::size_t item_bytes, const char* what) {
        if (item_bytes != 0 && count > (data_.size() - pos_) / item_bytes)
            fail(std::string(what) + ": " + std::to_string(count) +
                 " declared, but the rest of the file cannot hold them");
    }
    std::size_t pos() const { return pos_; }

    [[noreturn]] void fail(const std::string& message) const {
        fail_file(path_, "byte " + std::to_string(pos_) + ": " + message);
    }

private:
    std::string_view data_;
    const std::string& path_;
    bool swap_;
    std::size_t pos_;
};

// Sparse node tags -> 0-based indices. Dense table when the tag range is
// compact (the usual case), hash map otherwise.
class TagIndex {
public:
    void build(const std::vector<std::int64_t>& tags, const std::string& path) {
        if (tags.empty()) return;
        const auto [lo, hi] = std::minmax_element(tags.begin(), tags.end());
        min_ = *lo;
        const std::uint64_t span = static_cast<std::uint64_t>(*hi - *lo) + 1;
        dense_ = span <= 4 * static_cast<std::uint64_t>(tags.size()) + 1024;
        if (dense_) table_.assign(span, -1);
        for (std::size_t i = 0; i < tags.size(); ++i) {
            bool fresh = true;
            if (dense_) {
                std::int32_t& slot = table_[static_cast<std::size_t>(tags[i] - min_)];
                fresh = slot < 0;
                slot = static_cast<std::int32_t>(i);
            } else {
                fresh = map_.emplace(tags[i], static_cast<std::int32_t>(i)).second;
            }
            if (!fresh) fail_file(path, "duplicate node tag " + std::to_string(tags[i]) + " in $Nodes");
        }
    }
    /// Index of `tag`, or -1.
    std::int32_t find(std::int64_t tag) const {
        if (dense_) {
            if (tag < min_ || static_cast<std::uint64_t>(tag - min_) >= table_.size()) return -1;
            return table_[static_cast<std::size_t>(tag - min_)];
        }
        const auto it = map_.find(tag);
        return it == map_.end() ? -1 : it->second;
    }

private:
    bool dense_ = true;
    std::int64_t min_ = 0;
    std::vector<std::int32_t> table_;
    std::unordered_map<std::int64_t, std::int32_t> map_;
};

class GmshReader {
public:
    GmshReader(const std::string& data, const std::string& path) : data_(data), path_(path), sc_(data, path, '\0') {}

    Mesh read() {
        read_mesh_format();
        while (sc_.skip_space()) {
            const std::string_view header = sc_.next_token();
            if (header.size() < 2 || header[0] != '$')
                sc_.fail("expected a section header such as $Nodes, found '" + std::string(header.substr(0, 40)) + "'");
            const std::string name(header.substr(1));
            sc_.rest_of_line();
            if (name == "MeshFormat") sc_.fail("a second $MeshFormat section");
            if (name == "PhysicalNames") {
                read_physical_names();
            } else if (name == "Entities" && major_ == 4) {
                binary_ ? read_entities_binary() : read_entities_ascii();
            } else if (name == "Nodes") {
                if (have_nodes_) sc_.fail("a second $Nodes section");
                if (major_ == 4)
                    binary_ ? read_nodes4_binary() : read_nodes4_ascii();
                else
                    binary_ ? read_nodes2_binary() : read_nodes2_ascii();
                finish_nodes();
            } else if (name == "Elements") {
                if (!have_nodes_) sc_.fail("$Elements before $Nodes");
                if (have_elements_) sc_.fail("a second $Elements section");
                if (major_ == 4)
                    binary_ ? read_elements4_binary() : read_elements4_ascii();
                else
                    binary_ ? read_elements2_binary() : read_elements2_ascii();
                have_elements_ = true;
            } else if (name == "NodeData" || name == "ElementData" || name == "ElementNodeData") {
                read_data(name == "NodeData"      ? gmsh::DataKind::Node
                          : name == "ElementData" ? gmsh::DataKind::Element
                                                  : gmsh::DataKind::ElementNode);
            } else {
                // $Periodic, $PartitionedEntities, $Comments, ...
                skip_section(name);
            }
        }
        if (!have_nodes_) fail_file(path_, "no $Nodes section");
        if (!have_elements_) fail_file(path_, "no $Elements section");
        finish();
        return std::move(mesh_);
    }

private:
    std::string_view data_;
    const std::string& path_;
    TextScanner sc_;
    int major_ = 0;
    bool binary_ = false;
    int size_width_ = 8;  // bytes of a size_t in 4.1 binary files
    bool swap_ = false;
    Mesh mesh_;
    std::vector<std::int64_t> node_tags_;
    std::vector<NodeRun> node_runs_;
    TagIndex index_;
    bool have_nodes_ = false;
    bool have_elements_ = false;
    bool have_entities_ = false;
    Entities entities_;
    std::vector<int> block_entity_dim_;  // per block: the entity dimension from the file
    std::vector<gmsh::DataSection> data_sections_;
    std::unordered_map<std::int64_t, std::size_t> element_index_;  // element tag -> index over all blocks

    std::size_t remaining() const { return data_.size() - sc_.offset(); }

    // Moves the scanner to `pos` (>= its offset), keeping its line count right.
    void advance_to(std::size_t pos) {
        const std::size_t from = sc_.offset();
        const auto newlines = std::count(data_.begin() + static_cast<std::ptrdiff_t>(from),
                                         data_.begin() + static_cast<std::ptrdiff_t>(pos), '\n');
        sc_.seek(pos, sc_.line() + static_cast<int>(newlines));
    }

    // Fails when `count` items of at least `min_bytes` cannot fit in the rest of the file.
    void check_count(std::int64_t count, std::size_t min_bytes, const char* what) {
        if (static_cast<std::uint64_t>(count) > remaining() / min_bytes)
            sc_.fail(std::string(what) + " " + std::to_string(count) + " is more than the rest of the file can hold");
    }

    void expect_end(const std::string& name) {
        const std::string want = "$End" + name;
        const std::string_view token = sc_.next_token();
        if (token != want) {
            const std::string found = token.empty() ? "end of file" : "'" + std::string(token.substr(0, 40)) + "'";
            if (binary_)
                fail_file(path_, "byte " + std::to_string(sc_.offset()) + ": expected " + want + ", found " +
                                     (token.empty() ? found : "other data (wrong counts or a truncated file?)"));
            sc_.fail("expected " + want + ", found " + found + " (wrong counts?)");
        }
    }

    void skip_section(const std::string& name) {
        const std::string marker = "$End" + name;
        std::size_t pos = sc_.offset();
        for (;;) {
            pos = data_.find(marker, pos);
            if (pos == std::string_view::npos) sc_.fail("section $" + name + " is not closed by " + marker);
            const std::size_t after = pos + marker.size();
            if (after == data_.size() || std::isspace(static_cast<unsigned char>(data_[after]))) break;
            pos = after;
        }
        advance_to(pos);
        expect_end(name);
    }

    // ---- $MeshFormat -------------------------------------------------------

    void read_mesh_format() {
        if (!sc_.skip_space()) fail_file(path_, "empty file");
        const std::string_view header = sc_.next_token();
        if (header == "$NOD" || header == "$NOE")
            sc_.fail("MSH version 1 files are not supported (convert to MSH 2.2 or 4.1)");
        if (header != "$MeshFormat")
            sc_.fail("expected $MeshFormat at the start of a Gmsh file, found '" + std::string(header.substr(0, 40)) +
                     "'");
        const std::string version(sc_.expect_token("MSH version"));
        if (version == "2" || version == "2.0" || version == "2.1" || version == "2.2") {
            major_ = 2;
        } else if (version == "4.1") {
            major_ = 4;
        } else {
            sc_.fail("unsupported MSH version " + version.substr(0, 20) + " (supported: 2.2 and 4.1)");
        }
        binary_ = sc_.read_int_in("file type (0 ASCII, 1 binary)", 0, 1) == 1;
        const std::int64_t data_size = sc_.read_int("data size");
        if (binary_) {
            // 2.x: data-size is sizeof(double); 4.1: it is sizeof(size_t).
            if (major_ == 2 && data_size != 8) sc_.fail("unsupported binary data size " + std::to_string(data_size));
            if (major_ == 4 && data_size != 4 && data_size != 8)
                sc_.fail("unsupported size_t width " + std::to_string(data_size) + " (expected 4 or 8)");
            size_width_ = static_cast<int>(data_size);
            sc_.rest_of_line();
            // The integer 1, written in the file's byte order, tells the endianness.
            BinaryCursor cur(data_, sc_.offset(), path_, false);
            const std::int32_t one = cur.read_int("endianness check");
            if (one == 1)
                swap_ = false;
            else if (byteswapped(one) == 1)
                swap_ = true;
            else
                cur.fail("binary endianness check failed (expected the integer 1 after the format line)");
            advance_to(cur.pos());
        }
        expect_end("MeshFormat");
    }

    // ---- $PhysicalNames and $Entities (kept verbatim for writing back) -----

    void store_passthrough(const char* key, std::size_t body_start) {
        sc_.skip_space();
        std::string body(data_.substr(body_start, sc_.offset() - body_start));
        while (!body.empty() && (body.back() == ' ' || body.back() == '\t')) body.pop_back();
        if (!body.empty() && body.back() != '\n') body += '\n';
        mesh_.passthrough.emplace_back(key, std::move(body));
    }

    void read_physical_names() {
        const std::size_t body_start = sc_.offset();
        const std::int64_t n = sc_.read_int_in("number of physical names", 0, kMaxInt);
        for (std::int64_t i = 0; i < n; ++i) {
            sc_.read_int_in("physical dimension", 0, 3);
            sc_.read_int("physical tag");
            sc_.skip_space();
            const std::string_view name = sc_.rest_of_line();
            if (name.size() < 2 || name.front() != '"') sc_.fail("expected a quoted physical name");
        }
        store_passthrough(gmsh::kPhysicalNames, body_start);
        expect_end("PhysicalNames");
    }

    void read_entities_ascii() {
        const std::size_t body_start = sc_.offset();
        entities_ = gmsh::parse_entities_ascii(sc_);
        have_entities_ = true;
        store_passthrough(gmsh::kEntities, body_start);
        expect_end("Entities");
    }

    void read_entities_binary() {
        BinaryCursor cur(data_, sc_.offset(), path_, swap_);
        std::uint64_t counts[4];
        for (auto& c : counts) c = cur.read_size(size_width_, "entity count", static_cast<std::uint64_t>(kMaxInt));
        for (int d = 0; d < 4; ++d) {
            // tag + coordinates + physical count is the least an entity takes.
            cur.need(counts[d], 4 + (d == 0 ? 24 : 48) + static_cast<std::size_t>(size_width_), "entities");
            for (std::uint64_t i = 0; i < counts[d]; ++i) {
                Entity e;
                e.dim = d;
                e.tag = cur.read_int("entity tag");
                for (int k = 0; k < (d == 0 ? 3 : 6); ++k)
                    e.box[static_cast<std::size_t>(k)] = cur.read_double("entity coordinate");
                const std::uint64_t nphys = cur.read_size(size_width_, "number of physical tags", kMaxInt);
                cur.need(nphys, 4, "physical tags");
                for (std::uint64_t p = 0; p < nphys; ++p) e.physical.push_back(cur.read_int("physical tag"));
                if (d > 0) {
                    const std::uint64_t nb = cur.read_size(size_width_, "number of bounding entities", kMaxInt);
                    cur.need(nb, 4, "bounding entities");
                    for (std::uint64_t b = 0; b < nb; ++b) e.bounding.push_back(cur.read_int("bounding entity tag"));
                }
                entities_.list.push_back(std::move(e));
            }
        }
        have_entities_ = true;
        // Kept as ASCII text so that any writer (ASCII or binary) can use it.
        mesh_.passthrough.emplace_back(gmsh::kEntities, gmsh::entities_to_text(entities_));
        advance_to(cur.pos());
        expect_end("Entities");
    }

    // ---- $Nodes --------------------------------------------------------------

    void add_node(std::int64_t tag, const Vec3& p) {
        node_tags_.push_back(tag);
        mesh_.points.push_back(p);
    }

    Vec3 read_point_ascii() {
        Vec3 p;
        p[0] = sc_.read_double("x coordinate");
        p[1] = sc_.read_double("y coordinate");
        p[2] = sc_.read_double("z coordinate");
        return p;
    }

    std::int64_t read_tag_ascii(const char* what) {
        return sc_.read_int_in(what, 0, std::numeric_limits<std::int64_t>::max());
    }

    void read_nodes2_ascii() {
        const std::int64_t n = sc_.read_int_in("number of nodes", 0, kMaxInt);
        check_count(n, 8, "number of nodes");
        mesh_.points.reserve(static_cast<std::size_t>(n));
        node_tags_.reserve(static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i) {
            const std::int64_t tag = read_tag_ascii("node tag");
            add_node(tag, read_point_ascii());
        }
        expect_end("Nodes");
    }

    void read_nodes2_binary() {
        const std::int64_t n = sc_.read_int_in("number of nodes", 0, kMaxInt);
        sc_.rest_of_line();
        BinaryCursor cur(data_, sc_.offset(), path_, swap_);
        cur.need(static_cast<std::uint64_t>(n), 4 + 24, "nodes");
        mesh_.points.reserve(static_cast<std::size_t>(n));
        node_tags_.reserve(static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i) {
            const std::int32_t tag = cur.read_int("node tag");
            if (tag < 0) cur.fail("negative node tag " + std::to_string(tag));
            Vec3 p;
            for (double& c : p) c = cur.read_double("node coordinate");
            add_node(tag, p);
        }
        advance_to(cur.pos());
        expect_end("Nodes");
    }

    void read_nodes4_ascii() {
        const std::int64_t blocks = sc_.read_int_in("number of node blocks", 0, kMaxInt);
        const std::int64_t n = sc_.read_int_in("number of nodes", 0, kMaxInt);
        read_tag_ascii("minimum node tag");
        read_tag_ascii("maximum node tag");
        check_count(blocks, 8, "number of node blocks");
        check_count(n, 8, "number of nodes");
        mesh_.points.reserve(static_cast<std::size_t>(n));
        node_tags_.reserve(static_cast<std::size_t>(n));
        std::int64_t total = 0;
        for (std::int64_t b = 0; b < blocks; ++b) {
            NodeRun run;
            run.dim = static_cast<int>(sc_.read_int_in("entity dimension", 0, 3));
            run.tag = static_cast<int>(sc_.read_int_in("entity tag", -kMaxInt, kMaxInt));
            const bool parametric = sc_.read_int_in("parametric flag", 0, 1) == 1;
            const std::int64_t count = sc_.read_int_in("number of nodes in the block", 0, n - total);
            for (std::int64_t i = 0; i < count; ++i) node_tags_.push_back(read_tag_ascii("node tag"));
            for (std::int64_t i = 0; i < count; ++i) {
                mesh_.points.push_back(read_point_ascii());
                // Parametric coordinates (u, v, w up to the entity dimension) are dropped.
                if (parametric)
                    for (int k = 0; k < run.dim; ++k) sc_.read_double("parametric coordinate");
            }
            run.count = static_cast<std::size_t>(count);
            node_runs_.push_back(run);
            total += count;
        }
        if (total != n)
            sc_.fail("the $Nodes header declares " + std::to_string(n) + " nodes, but the blocks hold " +
                     std::to_string(total));
        expect_end("Nodes");
    }

    void read_nodes4_binary() {
        BinaryCursor cur(data_, sc_.offset(), path_, swap_);
        const auto w = size_width_;
        const std::uint64_t blocks = cur.read_size(w, "number of node blocks", kMaxInt);
        const std::uint64_t n = cur.read_size(w, "number of nodes", kMaxInt);
        cur.read_size(w, "minimum node tag", std::numeric_limits<std::uint64_t>::max());
        cur.read_size(w, "maximum node tag", std::numeric_limits<std::uint64_t>::max());
        cur.need(blocks, 12 + static_cast<std::size_t>(w), "node blocks");
        cur.need(n, static_cast<std::size_t>(w) + 24, "nodes");
        mesh_.points.reserve(n);
        node_tags_.reserve(n);
        std::uint64_t total = 0;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            NodeRun run;
            run.dim = cur.read_int("entity dimension");
            if (run.dim < 0 || run.dim > 3)
                cur.fail("entity dimension " + std::to_string(run.dim) + " out of range [0, 3]");
            run.tag = cur.read_int("entity tag");
            const std::int32_t parametric = cur.read_int("parametric flag");
            if (parametric != 0 && parametric != 1) cur.fail("parametric flag must be 0 or 1");
            const std::uint64_t count = cur.read_size(w, "number of nodes in the block", n - total);
            const std::size_t stride = 3 + (parametric ? static_cast<std::size_t>(run.dim) : 0);
            cur.need(count, static_cast<std::size_t>(w) + 8 * stride, "nodes in the block");
            for (std::uint64_t i = 0; i < count; ++i) {
                const std::uint64_t tag = cur.read_size(w, "node tag", std::numeric_limits<std::int64_t>::max());
                node_tags_.push_back(static_cast<std::int64_t>(tag));
            }
            for (std::uint64_t i = 0; i < count; ++i) {
                Vec3 p;
                for (double& c : p) c = cur.read_double("node coordinate");
                for (std::size_t k = 3; k < stride; ++k) cur.read_double("parametric coordinate");
                mesh_.points.push_back(p);
            }
            run.count = count;
            node_runs_.push_back(run);
            total += count;
        }
        if (total != n)
            cur.fail("the $Nodes header declares " + std::to_string(n) + " nodes, but the blocks hold " +
                     std::to_string(total));
        advance_to(cur.pos());
        expect_end("Nodes");
    }

    void finish_nodes() {
        index_.build(node_tags_, path_);
        have_nodes_ = true;
    }

    // ---- $Elements -------------------------------------------------------------

    // Room for `count` more elements of k nodes (the counts were checked
    // against the file size): no growth by doubling over a large block.
    static void reserve_for(ElementBlock& block, std::size_t count, int k) {
        reserve_more(block.nodes, count * static_cast<std::size_t>(k));
        reserve_more(block.entity, count);
        reserve_more(block.ids, count);
    }

    // The block that takes the next element: the last one when it has the same
    // type and entity (consecutive elements are grouped), else a new one.
    ElementBlock& block_for(ElementType type, int entity_dim, int entity_tag) {
        if (!mesh_.blocks.empty()) {
            ElementBlock& last = mesh_.blocks.back();
            if (last.type == type && block_entity_dim_.back() == entity_dim && !last.entity.empty() &&
                last.entity.back() == entity_tag)
                return last;
        }
        mesh_.blocks.emplace_back();
        mesh_.blocks.back().type = type;
        block_entity_dim_.push_back(entity_dim);
        return mesh_.blocks.back();
    }

    // Resolves a node tag; `fail` reports the problem in the right style (line or byte).
    template <class Fail>
    std::int32_t node_index(std::int64_t tag, std::int64_t element_tag, Fail&& fail) {
        const std::int32_t v = index_.find(tag);
        if (v < 0)
            fail("element " + std::to_string(element_tag) + " refers to node " + std::to_string(tag) +
                 ", which is not in $Nodes");
        return v;
    }

    // The linear type of element code `code`; for any other code the error
    // names `where` (an element or a block) and what the code is.
    ElementType element_type_ascii(std::int64_t code, const std::string& where) {
        const auto type = gmsh::element_type_from_gmsh(code);
        if (!type) sc_.fail(where + ": " + gmsh::unsupported_type_problem(code, path_));
        return *type;
    }

    ElementType element_type_binary(std::int64_t code, const std::string& where, const BinaryCursor& cur) {
        const auto type = gmsh::element_type_from_gmsh(code);
        if (!type) cur.fail(where + ": " + gmsh::unsupported_type_problem(code, path_));
        return *type;
    }

    void read_elements2_ascii() {
        const std::int64_t n = sc_.read_int_in("number of elements", 0, kMaxInt);
        check_count(n, 8, "number of elements");
        auto fail = [this](const std::string& m) { sc_.fail(m); };
        for (std::int64_t i = 0; i < n; ++i) {
            const std::int64_t id = read_tag_ascii("element tag");
            const ElementType type = element_type_ascii(sc_.read_int("element type"), "element " + std::to_string(id));
            const std::int64_t ntags = sc_.read_int_in("number of tags", 0, kMaxInt);
            std::int32_t physical = 0;
            std::int32_t elementary = 0;
            for (std::int64_t t = 0; t < ntags; ++t) {
                // tag 1: physical, tag 2: elementary, further tags: partitions (ignored).
                const auto v = static_cast<std::int32_t>(sc_.read_int_in("element tag value", -kMaxInt, kMaxInt));
                if (t == 0) physical = v;
                if (t == 1) elementary = v;
            }
            ElementBlock& block = block_for(type, topological_dimension(type), elementary);
            for (int k = 0; k < nodes_per_element(type); ++k)
                block.nodes.push_back(node_index(read_tag_ascii("node tag"), id, fail));
            block.ref.push_back(physical);
            block.entity.push_back(elementary);
            block.ids.push_back(id);
        }
        expect_end("Elements");
    }

    void read_elements2_binary() {
        const std::int64_t n = sc_.read_int_in("number of elements", 0, kMaxInt);
        sc_.rest_of_line();
        BinaryCursor cur(data_, sc_.offset(), path_, swap_);
        auto fail = [&cur](const std::string& m) { cur.fail(m); };
        std::int64_t done = 0;
        int group = 0;
        while (done < n) {
            // Each group: element type, number of elements that follow, number of tags.
            const std::int32_t code = cur.read_int("element type");
            const std::int32_t count = cur.read_int("number of elements in the group");
            const std::int32_t ntags = cur.read_int("number of tags");
            const ElementType type = element_type_binary(code, "element group " + std::to_string(++group), cur);
            if (count <= 0 || count > n - done)
                cur.fail("element group of " + std::to_string(count) + " elements does not fit the declared total " +
                         std::to_string(n));
            if (ntags < 0) cur.fail("negative number of tags");
            const int k = nodes_per_element(type);
            cur.need(static_cast<std::uint64_t>(count),
                     4 * (1 + static_cast<std::size_t>(ntags) + static_cast<std::size_t>(k)), "elements");
            for (std::int32_t i = 0; i < count; ++i) {
                const std::int32_t id = cur.read_int("element tag");
                std::int32_t physical = 0;
                std::int32_t elementary = 0;
                for (std::int32_t t = 0; t < ntags; ++t) {
                    const std::int32_t v = cur.read_int("element tag value");
                    if (t == 0) physical = v;
                    if (t == 1) elementary = v;
                }
                ElementBlock& block = block_for(type, topological_dimension(type), elementary);
                for (int j = 0; j < k; ++j) block.nodes.push_back(node_index(cur.read_int("node tag"), id, fail));
                block.ref.push_back(physical);
                block.entity.push_back(elementary);
                block.ids.push_back(id);
            }
            done += count;
        }
        advance_to(cur.pos());
        expect_end("Elements");
    }

    void read_elements4_ascii() {
        const std::int64_t blocks = sc_.read_int_in("number of element blocks", 0, kMaxInt);
        const std::int64_t n = sc_.read_int_in("number of elements", 0, kMaxInt);
        read_tag_ascii("minimum element tag");
        read_tag_ascii("maximum element tag");
        check_count(blocks, 8, "number of element blocks");
        check_count(n, 4, "number of elements");
        auto fail = [this](const std::string& m) { sc_.fail(m); };
        std::int64_t total = 0;
        for (std::int64_t b = 0; b < blocks; ++b) {
            const int dim = static_cast<int>(sc_.read_int_in("entity dimension", 0, 3));
            const auto tag = static_cast<std::int32_t>(sc_.read_int_in("entity tag", -kMaxInt, kMaxInt));
            const ElementType type =
                element_type_ascii(sc_.read_int("element type"), "element block " + std::to_string(b + 1));
            const std::int64_t count = sc_.read_int_in("number of elements in the block", 0, n - total);
            const int k = nodes_per_element(type);
            if (count == 0) continue;
            // One block for the whole run (a new one, or the last when it continues it).
            ElementBlock& block = block_for(type, dim, tag);
            reserve_for(block, static_cast<std::size_t>(count), k);
            for (std::int64_t i = 0; i < count; ++i) {
                const std::int64_t id = read_tag_ascii("element tag");
                for (int j = 0; j < k; ++j) block.nodes.push_back(node_index(read_tag_ascii("node tag"), id, fail));
                block.entity.push_back(tag);
                block.ids.push_back(id);
            }
            total += count;
        }
        if (total != n)
            sc_.fail("the $Elements header declares " + std::to_string(n) + " elements, but the blocks hold " +
                     std::to_string(total));
        expect_end("Elements");
    }

    void read_elements4_binary() {
        BinaryCursor cur(data_, sc_.offset(), path_, swap_);
        auto fail = [&cur](const std::string& m) { cur.fail(m); };
        const auto w = size_width_;
        const auto ws = static_cast<std::size_t>(w);
        const std::uint64_t blocks = cur.read_size(w, "number of element blocks", kMaxInt);
        const std::uint64_t n = cur.read_size(w, "number of elements", kMaxInt);
        cur.read_size(w, "minimum element tag", std::numeric_limits<std::uint64_t>::max());
        cur.read_size(w, "maximum element tag", std::numeric_limits<std::uint64_t>::max());
        cur.need(blocks, 12 + ws, "element blocks");
        cur.need(n, 2 * ws, "elements");
        std::uint64_t total = 0;
        constexpr auto kMaxTag = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const std::int32_t dim = cur.read_int("entity dimension");
            if (dim < 0 || dim > 3) cur.fail("entity dimension " + std::to_string(dim) + " out of range [0, 3]");
            const std::int32_t tag = cur.read_int("entity tag");
            const ElementType type =
                element_type_binary(cur.read_int("element type"), "element block " + std::to_string(b + 1), cur);
            const std::uint64_t count = cur.read_size(w, "number of elements in the block", n - total);
            const int k = nodes_per_element(type);
            cur.need(count, ws * (1 + static_cast<std::size_t>(k)), "elements in the block");
            if (count == 0) continue;
            ElementBlock& block = block_for(type, dim, tag);  // one block for the whole run
            reserve_for(block, static_cast<std::size_t>(count), k);
            for (std::uint64_t i = 0; i < count; ++i) {
                const auto id = static_cast<std::int64_t>(cur.read_size(w, "element tag", kMaxTag));
                for (int j = 0; j < k; ++j) {
                    const auto node = static_cast<std::int64_t>(cur.read_size(w, "node tag", kMaxTag));
                    block.nodes.push_back(node_index(node, id, fail));
                }
                block.entity.push_back(tag);
                block.ids.push_back(id);
            }
            total += count;
        }
        if (total != n)
            cur.fail("the $Elements header declares " + std::to_string(n) + " elements, but the blocks hold " +
                     std::to_string(total));
        advance_to(cur.pos());
        expect_end("Elements");
    }

    // ---- $NodeData, $ElementData, $ElementNodeData ---------------------------

    void read_data(gmsh::DataKind kind) {
        gmsh::DataSection d;
        d.kind = kind;
        gmsh::read_data_header(sc_, d);
        if (!binary_) {
            gmsh::read_data_records(sc_, d, remaining());
        } else {
            sc_.rest_of_line();
            BinaryCursor cur(data_, sc_.offset(), path_, swap_);
            const auto records = static_cast<std::uint64_t>(d.ints[2]);
            const auto k = static_cast<std::size_t>(d.components());
            cur.need(records, 4 + 8 * k, "data records");
            d.tags.reserve(static_cast<std::size_t>(records));
            for (std::uint64_t r = 0; r < records; ++r) {
                d.tags.push_back(cur.read_int("data tag"));
                std::size_t count = k;
                if (kind == gmsh::DataKind::ElementNode) {
                    const std::int32_t n = cur.read_int("number of nodes per element");
                    if (n < 1 || n > 1000) cur.fail("invalid number of nodes per element " + std::to_string(n));
                    d.nodes.push_back(n);
                    count = k * static_cast<std::size_t>(n);
                }
                cur.need(count, 8, "data values");
                for (std::size_t i = 0; i < count; ++i) d.values.push_back(cur.read<double>("data value"));
            }
            advance_to(cur.pos());
        }
        expect_end(gmsh::data_section_name(kind));
        data_sections_.push_back(std::move(d));
    }

    // The 0-based indices of the section's records (over the vertices, or over
    // the elements of all blocks in order) when the section is one plain
    // array covering each exactly once; else nothing.
    std::optional<std::vector<std::size_t>> plain_slots(const gmsh::DataSection& d) {
        if (d.kind == gmsh::DataKind::ElementNode || d.strings.size() != 1 || d.reals.size() > 1 ||
            (d.reals.size() == 1 && d.reals[0] != 0.0) || d.ints.size() != 3 || d.ints[0] != 0)
            return std::nullopt;
        const bool nodes = d.kind == gmsh::DataKind::Node;
        std::size_t n = mesh_.points.size();
        if (!nodes) {
            n = 0;
            for (const ElementBlock& block : mesh_.blocks) n += block.size();
            if (element_index_.empty()) {
                std::size_t at = 0;
                for (const ElementBlock& block : mesh_.blocks)
                    for (std::int64_t id : block.ids) element_index_.emplace(id, at++);
            }
        }
        if (d.tags.size() != n) return std::nullopt;
        std::vector<std::size_t> slots(n);
        std::vector<bool> seen(n, false);
        for (std::size_t r = 0; r < n; ++r) {
            std::size_t slot = 0;
            if (nodes) {
                const std::int32_t v = index_.find(d.tags[r]);
                if (v < 0) return std::nullopt;
                slot = static_cast<std::size_t>(v);
            } else {
                const auto it = element_index_.find(d.tags[r]);
                if (it == element_index_.end()) return std::nullopt;
                slot = it->second;
            }
            if (seen[slot]) return std::nullopt;
            seen[slot] = true;
            slots[r] = slot;
        }
        return slots;
    }

    void finish_data() {
        for (const gmsh::DataSection& d : data_sections_) {
            const auto slots = plain_slots(d);
            if (!slots) {
                mesh_.passthrough.emplace_back(gmsh::data_key(d.kind), gmsh::data_to_text(d));
                continue;
            }
            const auto k = static_cast<std::size_t>(d.components());
            DataArray a = data::make(d.name(), d.components(), ValueType::Float64);
            a.reals.resize(d.values.size());
            for (std::size_t r = 0; r < slots->size(); ++r)
                for (std::size_t c = 0; c < k; ++c) a.reals[(*slots)[r] * k + c] = d.values[r * k + c];
            (d.kind == gmsh::DataKind::Node ? mesh_.point_data : mesh_.cell_data).push_back(std::move(a));
        }
    }

    // ---- the end ---------------------------------------------------------------

    void finish() {
        finish_data();
        mesh_.dimension = 3;  // Gmsh always stores x, y and z
        mesh_.point_ids = std::move(node_tags_);
        if (major_ == 4) {
            // In MSH 4.1 an element's physical tag is that of its entity.
            if (have_entities_)
                for (std::size_t b = 0; b < mesh_.blocks.size(); ++b) {
                    ElementBlock& block = mesh_.blocks[b];
                    block.ref.resize(block.size());
                    for (std::size_t e = 0; e < block.size(); ++e)
                        block.ref[e] = entities_.first_physical(block_entity_dim_[b], block.entity[e]);
                }
            mesh_.passthrough.emplace_back(gmsh::kNodeEntities, gmsh::node_runs_to_text(node_runs_));
            if (have_entities_) take_model();
        }
    }

    // The model the mesh was made from: each vertex's place (the entity of its
    // node block, listed in $Entities or not) and the curves' end points.
    // Vertices are the nodes in file order, so the runs give the places.
    void take_model() {
        mesh_.vertex_places.reserve(mesh_.points.size());
        for (const NodeRun& run : node_runs_)
            mesh_.vertex_places.insert(mesh_.vertex_places.end(), run.count,
                                       ModelPlace{static_cast<std::int8_t>(run.dim), run.tag});
        for (const Entity& e : entities_.list) {
            if (e.dim != 1) continue;
            ModelCurve curve{e.tag, {}};
            for (int b : e.bounding) {
                if (b == std::numeric_limits<int>::min())
                    fail_file(path_, "$Entities: curve " + std::to_string(e.tag) + " has bounding point tag " +
                                         std::to_string(b) + ", out of range");
                curve.points.push_back(b < 0 ? -b : b);  // the sign is the orientation
            }
            mesh_.model_curves.push_back(std::move(curve));
        }
        std::stable_sort(mesh_.model_curves.begin(), mesh_.model_curves.end(),
                         [](const ModelCurve& a, const ModelCurve& b) { return a.tag < b.tag; });
        for (std::size_t c = 1; c < mesh_.model_curves.size(); ++c)
            if (mesh_.model_curves[c].tag == mesh_.model_curves[c - 1].tag)
                fail_file(path_, "$Entities lists curve " + std::to_string(mesh_.model_curves[c].tag) + " twice");
    }
};

// JIGSAW also uses ".msh"; its files start with "# comments" and "MSHID=" in
// any letter case. Such content is handed to the JIGSAW reader, so a .msh
// file reads correctly whatever the content sniffing decided.
bool is_jigsaw_content(const std::string& data) {
    std::size_t pos = 0;
    for (;;) {
        while (pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
        if (pos >= data.size() || data[pos] != '#') break;
        pos = data.find('\n', pos);
        if (pos == std::string::npos) return false;
    }
    static constexpr std::string_view kKey = "mshid";
    if (data.size() - pos < kKey.size()) return false;
    for (std::size_t i = 0; i < kKey.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(data[pos + i])) != kKey[i]) return false;
    return true;
}

}  // namespace

Mesh read_gmsh(const std::string& data, const std::string& path) {
    if (is_jigsaw_content(data)) return read_jigsaw(data, path);
    return GmshReader(data, path).read();
}

}  // namespace dmo::io
