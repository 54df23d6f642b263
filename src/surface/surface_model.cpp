// SurfaceModel: frames, patches, blending (eq. 13), feature curves and the
// nearest-original-vertex search. The combinatorial construction steps are in
// surface_features.cpp.
#include "surface/surface_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dmo/error.hpp"
#include "mesh/element_slot.hpp"
#include "mesh/keep_if_new.hpp"
#include "mesh/vec.hpp"
#include "parallel/thread_count.hpp"
#include "parallel/vertex_chunks.hpp"
#include "surface/patch_fit.hpp"

namespace dmo {
namespace {

constexpr double kBlendEps = 1e-20;      // eq. 13's epsilon, relative to h_k^2
constexpr double kTwoRingWeight = 0.25;  // weight of two-ring samples in fits
constexpr double kPoorCondition = 1e-3;  // quadratic fits below this add the two-ring
constexpr int kCurveSearchSegments = 32;
constexpr double kFarHint = 4.0;  // walks start only within this many one-ring extents of the hint

void validate_edges(std::size_t vertex_count, const std::vector<std::int32_t>& user_edges) {
    if (user_edges.size() % 2 != 0) throw InputError("surface model: user feature edge list has an odd length");
    const auto n = static_cast<std::int64_t>(vertex_count);
    for (std::int32_t v : user_edges)
        if (v < 0 || v >= n) throw InputError("surface model: user feature edge vertex " + std::to_string(v) + " out of range");
}

void validate_input(const std::vector<Vec3>& points, const std::vector<std::int32_t>& triangles,
                    const std::vector<std::int32_t>& user_edges) {
    if (triangles.size() % 3 != 0) throw InputError("surface model: triangle index count is not a multiple of 3");
    for (std::size_t i = 0; i < points.size(); ++i)
        for (double c : points[i])
            if (!std::isfinite(c))
                throw InputError("surface model: vertex " + std::to_string(i) + " has a non-finite coordinate");
    const auto n = static_cast<std::int64_t>(points.size());
    for (std::size_t i = 0; i < triangles.size(); ++i)
        if (triangles[i] < 0 || triangles[i] >= n)
            throw InputError("surface model: triangle " + std::to_string(i / 3) + " has vertex index " +
                             std::to_string(triangles[i]) + " out of range");
    validate_edges(points.size(), user_edges);
}

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

// Where every map of the model meets a patch: (u, v) of the offset in the
// patch's frame, w = a u^2 + b uv + c v^2, and the point origin + u t1 + v t2
// + w n. Inlined into the vectorised loops, which then still vectorise.
[[gnu::always_inline]] inline void SurfaceModel::point_above(const Patch& p, const double (&e)[3], double (&out)[3]) {
    const Frame& f = p.frame;
    const double u = e[0] * f.t1[0] + e[1] * f.t1[1] + e[2] * f.t1[2], v = e[0] * f.t2[0] + e[1] * f.t2[1] + e[2] * f.t2[2];
    const double w = p.a * u * u + p.b * u * v + p.c * v * v;
    for (int c = 0; c < 3; ++c) out[c] = f.origin[c] + (u * f.t1[c] + v * f.t2[c] + w * f.normal[c]);
}

SurfaceModel::SurfaceModel(std::vector<Vec3> points, std::vector<std::int32_t> triangles, const SurfaceModelOptions& options,
                           std::vector<std::int32_t> user_feature_edges, std::vector<std::int32_t> user_corners)
    : points_(std::move(points)), triangles_(std::move(triangles)) {
    validate_input(points_, triangles_, user_feature_edges);
    threads_ = options.threads;
    const std::size_t faces = triangles_.size() / 3;
    topology_ = build_surface_topology(triangles_, points_.size());
    counts_.degenerate_faces = topology_.degenerate_faces;
    orient_faces();
    face_unit_.assign(faces, Vec3{0, 0, 0});
    for (std::size_t f = 0; f < faces; ++f) {
        if (topology_.degenerate[f]) continue;
        const Vec3 &a = points_[static_cast<std::size_t>(oriented_[3 * f])],
                   &b = points_[static_cast<std::size_t>(oriented_[3 * f + 1])],
                   &c = points_[static_cast<std::size_t>(oriented_[3 * f + 2])];
        face_unit_[f] = normalized(cross(b - a, c - a));
    }
    detect_features(options, user_feature_edges);
    if (!options.features_only) finish(options, user_corners);
}

void SurfaceModel::complete(const SurfaceModelOptions& options, const std::vector<std::int32_t>& feature_edges,
                            const std::vector<std::int32_t>& user_corners) {
    if (finished_) throw std::logic_error("SurfaceModel::complete: the model is already complete");
    validate_edges(points_.size(), feature_edges);  // points and triangles were checked by the constructor
    // Feature detection again, with these options and edges (its counts restart).
    counts_.feature_edges = counts_.boundary_edges = counts_.non_manifold_edges = counts_.seam_edges = 0;
    counts_.user_edges_ignored = 0;
    detect_features(options, feature_edges);
    finish(options, user_corners);
}

void SurfaceModel::finish(const SurfaceModelOptions& options, const std::vector<std::int32_t>& user_corners) {
    const std::size_t n = points_.size();
    finished_ = true;
    threads_ = options.threads;
    build_sectors();
    classify_vertices(options, user_corners);
    // Slots of the vertices whose frame (and, for Feature vertices, curve) is stored:
    // those with faces that are not Smooth (compact: a tet mesh's interior has none).
    frame_slot_.assign(n, -1);
    std::int32_t others = 0;
    for (std::size_t k = 0; k < n; ++k)
        if (kind_[k] != SurfaceVertexKind::Smooth && !topology_.vertex_faces.row(k).empty()) frame_slot_[k] = others++;
    other_frames_.assign(static_cast<std::size_t>(others), Frame{});
    build_feature_lines();

    // Scales: mean and max one-ring distance; a global mean for isolated vertices.
    scale_.assign(n, 0.0);
    reach_.assign(n, 0.0);
    double total = 0;
    std::size_t count = 0;
    for (std::size_t v = 0; v < n; ++v) {
        const auto r = topology_.vertex_neighbors.row(v);
        for (std::int32_t w : r) {
            const double d = norm(points_[static_cast<std::size_t>(w)] - points_[v]);
            scale_[v] += d;
            reach_[v] = std::max(reach_[v], d);
        }
        total += scale_[v];
        count += r.size();
        if (!r.empty()) scale_[v] /= static_cast<double>(r.size());
    }
    const double global = count > 0 && total > 0 ? total / static_cast<double>(count) : 1.0;
    for (double& h : scale_)
        if (!(h > 0)) h = global;

    build_frames_and_patches(options);
    build_blend_sets();
    build_search(resolve_threads(options.threads));
}

// ---------------------------------------------------------------------------
// Frames and patches

namespace {

// Position of k in oriented triangle t and the two following vertices (a, b).
void corner_of(const std::int32_t* t, std::int32_t k, std::int32_t& a, std::int32_t& b) {
    const int i = first_slot<3>(t, k);
    a = t[(i + 1) % 3];
    b = t[(i + 2) % 3];
}

}  // namespace

Vec3 SurfaceModel::fan_normal(std::size_t k, std::span<const std::int32_t> fan) const {
    // Angle-weighted (Thuermer-Wuethrich), with fallbacks for fans whose normals cancel.
    Vec3 angle_sum{0, 0, 0}, area_sum{0, 0, 0}, first{0, 0, 0};
    double angles = 0;
    for (std::int32_t f : fan) {
        std::int32_t a, b;
        corner_of(&oriented_[3 * static_cast<std::size_t>(f)], static_cast<std::int32_t>(k), a, b);
        const Vec3 ea = points_[static_cast<std::size_t>(a)] - points_[k], eb = points_[static_cast<std::size_t>(b)] - points_[k];
        const Vec3 c = cross(ea, eb);
        const double angle = std::atan2(norm(c), dot(ea, eb));
        const Vec3& nf = face_unit_[static_cast<std::size_t>(f)];
        angle_sum = angle_sum + angle * nf;
        area_sum = area_sum + c;
        angles += angle;
        if (norm2(first) == 0) first = nf;
    }
    if (norm(angle_sum) > 1e-12 * angles) return normalized(angle_sum);
    if (norm2(area_sum) > 0) return normalized(area_sum);
    return norm2(first) > 0 ? first : Vec3{0, 0, 1};
}

struct SurfaceModel::FitScratch {
    std::vector<std::int32_t> faces, ring, ring2;
    std::vector<FitSample> one, all;
};

// Frame and quadratic patch of sector s of vertex k.
SurfaceModel::Patch SurfaceModel::fit_sector(std::size_t k, std::int32_t s, const SurfaceModelOptions& options,
                                             FitScratch& w) const {
    const auto row = topology_.vertex_faces.row(k);
    const auto base = static_cast<std::size_t>(topology_.vertex_faces.offsets[k]);
    const double h = scale_[k];
    w.faces.clear();
    w.ring.clear();
    w.ring2.clear();
    for (std::size_t i = 0; i < row.size(); ++i)
        if (slot_sector_[base + i] == s) w.faces.push_back(row[i]);
    for (std::int32_t f : w.faces) {
        std::int32_t a, b;
        corner_of(&oriented_[3 * static_cast<std::size_t>(f)], static_cast<std::int32_t>(k), a, b);
        w.ring.push_back(a);
        w.ring.push_back(b);
        // Two-ring: across the outer edge, unless that edge is a feature.
        const std::int32_t e = face_edge(f, a, b);
        if (e < 0 || edge_feature_[static_cast<std::size_t>(e)]) continue;
        for (std::int32_t g : topology_.edge_faces.row(static_cast<std::size_t>(e)))
            if (g != f)
                for (int j = 0; j < 3; ++j)
                    w.ring2.push_back(oriented_[3 * static_cast<std::size_t>(g) + static_cast<std::size_t>(j)]);
    }
    std::sort(w.ring.begin(), w.ring.end());
    w.ring.erase(std::unique(w.ring.begin(), w.ring.end()), w.ring.end());
    std::sort(w.ring2.begin(), w.ring2.end());
    w.ring2.erase(std::unique(w.ring2.begin(), w.ring2.end()), w.ring2.end());
    w.one.clear();
    for (std::int32_t v : w.ring) w.one.push_back({points_[static_cast<std::size_t>(v)], 1.0});
    w.all = w.one;
    for (std::int32_t v : w.ring2)
        if (v != static_cast<std::int32_t>(k) && !std::binary_search(w.ring.begin(), w.ring.end(), v))
            w.all.push_back({points_[static_cast<std::size_t>(v)], kTwoRingWeight});

    Patch p;
    p.vertex = static_cast<std::int32_t>(k);
    p.frame = make_frame(points_[k], fan_normal(k, w.faces));
    if (options.refine_normals) p.frame = make_frame(points_[k], jet_normal(p.frame, h, w.all));
    if (kind_[k] == SurfaceVertexKind::Smooth || options.sector_patches) {
        QuadraticFit fit = fit_quadratic(p.frame, h, w.one, kPoorCondition);
        if (fit.condition < kPoorCondition && w.all.size() > w.one.size()) {
            const QuadraticFit wider = fit_quadratic(p.frame, h, w.all, std::nextafter(fit.condition, 1.0));
            if (wider.condition > fit.condition) fit = wider;
        }
        p.a = fit.coeffs[0];
        p.b = fit.coeffs[1];
        p.c = fit.coeffs[2];
    }
    return p;
}

// Vertices are independent: fitted in parallel into fixed slots (deterministic).
void SurfaceModel::build_frames_and_patches(const SurfaceModelOptions& options) {
    const std::size_t n = points_.size();
    patch_begin_.assign(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k) patch_begin_[k + 1] = patch_begin_[k] + sector_count_[k];
    patches_.assign(static_cast<std::size_t>(patch_begin_[n]), Patch{});
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel num_threads(resolve_threads(options.threads))
    {
        FitScratch scratch;
#pragma omp for schedule(dynamic, 256)
        for (std::int64_t ki = 0; ki < count; ++ki) {
            const auto k = static_cast<std::size_t>(ki);
            for (std::int32_t s = 0; s < sector_count_[k]; ++s)
                patches_[static_cast<std::size_t>(patch_begin_[k] + s)] = fit_sector(k, s, options, scratch);
            if (frame_slot_[k] >= 0) other_frames_[static_cast<std::size_t>(frame_slot_[k])] = make_frame(points_[k], fan_normal(k, topology_.vertex_faces.row(k)));
        }
    }
}

// Patch P of (k, sector s) blends with itself and, for each face of the sector
// and each other vertex j of the face, the patch of j's sector holding the face.
void SurfaceModel::build_blend_sets() {
    // Vertex chunks in parallel, each into its own list, concatenated in
    // vertex order: the same Csr for any thread count.
    const std::size_t n = points_.size();
    const int threads = n < 4096 ? 1 : resolve_threads(threads_);
    std::vector<Csr> part(static_cast<std::size_t>(std::max(1, threads)));
    for_vertex_chunks(n, threads, [&](std::size_t begin, std::size_t end, int chunk) {
        Csr& out = part[static_cast<std::size_t>(chunk)];
        out.offsets.clear();
        std::vector<std::int32_t> set;
        for (std::size_t k = begin; k < end; ++k) {
            const auto row = topology_.vertex_faces.row(k);
            const auto base = static_cast<std::size_t>(topology_.vertex_faces.offsets[k]);
            for (std::int32_t s = 0; s < sector_count_[k]; ++s) {
                const std::int32_t self = patch_begin_[k] + s;
                set.clear();
                for (std::size_t i = 0; i < row.size(); ++i) {
                    if (slot_sector_[base + i] != s) continue;
                    const auto f = static_cast<std::size_t>(row[i]);
                    for (int corner = 0; corner < 3; ++corner) {
                        const auto j = static_cast<std::size_t>(triangles_[3 * f + static_cast<std::size_t>(corner)]);
                        if (j == k) continue;
                        if (sector_count_[j] == 1) {  // one patch holds every face of j
                            set.push_back(patch_begin_[j]);
                            continue;
                        }
                        const auto rj = topology_.vertex_faces.row(j);
                        const auto slot = static_cast<std::size_t>(std::lower_bound(rj.begin(), rj.end(), row[i]) - rj.begin());
                        set.push_back(patch_begin_[j] + slot_sector_[static_cast<std::size_t>(topology_.vertex_faces.offsets[j]) + slot]);
                    }
                }
                std::sort(set.begin(), set.end());
                set.erase(std::unique(set.begin(), set.end()), set.end());
                out.items.push_back(self);
                out.items.insert(out.items.end(), set.begin(), set.end());
                out.offsets.push_back(static_cast<std::int32_t>(out.items.size()));  // row ends, local
            }
        }
    });
    blend_ = Csr{};
    std::size_t total = 0;
    for (const Csr& p : part) total += p.items.size();
    blend_.items.reserve(total);
    for (const Csr& p : part) {
        const auto shift = static_cast<std::int32_t>(blend_.items.size());
        blend_.items.insert(blend_.items.end(), p.items.begin(), p.items.end());
        for (std::int32_t end : p.offsets) blend_.offsets.push_back(shift + end);
    }
}

// ---------------------------------------------------------------------------
// Search structures

void SurfaceModel::build_search(int threads) {
    const std::size_t n = points_.size();
    std::int32_t parts = 0;
    for (std::int32_t p : face_part_) parts = std::max(parts, p + 1);
    const auto lines = static_cast<std::int32_t>(line_closed_.size());
    class_.assign(n, parts + lines);  // Corners (and isolated vertices): one class
    for (std::size_t v = 0; v < n; ++v) {
        if (kind_[v] == SurfaceVertexKind::Smooth) class_[v] = face_part_[static_cast<std::size_t>(topology_.vertex_faces.row(v)[0])];
        if (kind_[v] == SurfaceVertexKind::Feature) class_[v] = parts + line_[v];
    }
    // Vertices without faces (a tet mesh's interior) are not on the surface: in no tree.
    const auto on_surface = [&](std::size_t v) { return !topology_.vertex_faces.row(v).empty(); };
    std::vector<std::vector<std::int32_t>> members(static_cast<std::size_t>(parts + lines + 1));
    std::vector<std::int32_t> everyone;
    for (std::size_t v = 0; v < n; ++v)
        if (on_surface(v)) {
            members[static_cast<std::size_t>(class_[v])].push_back(static_cast<std::int32_t>(v));
            everyone.push_back(static_cast<std::int32_t>(v));
        }
    const std::size_t surface_vertices = everyone.size();
    all_tree_ = KdTree(points_, std::move(everyone));
    class_tree_.clear();
    for (auto& m : members) {
        if (8 * m.size() >= 7 * surface_vertices) class_tree_.emplace_back();  // asked through all_tree_ (class_nearest)
        else class_tree_.emplace_back(points_, std::move(m));
    }

    // Certified radius: half the distance to the nearest member outside {v} and its one-ring
    // (or half a lower bound of it: any lower bound certifies).
    class_radius2_.assign(n, 0.0);
    all_radius2_.assign(n, 0.0);
    const auto count = static_cast<std::int64_t>(n);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads)
    for (std::int64_t vv = 0; vv < count; ++vv) {
        const auto v = static_cast<std::size_t>(vv);
        if (!on_surface(v)) continue;
        const auto vi = static_cast<std::int32_t>(v);
        auto outside = [&](std::int32_t i) { return i != vi && !is_neighbor(vi, i); };
        // Searched only as far as a walk is ever trusted (kFarHint one-ring
        // extents): a radius capped there still certifies every walk that
        // needs it, and the bound prunes most of the tree.
        const double cap = kFarHint * (reach_[v] + scale_[v]), cap2 = cap * cap;
        const KdTree::Hit any = all_tree_.nearest(points_[v], outside, cap2);
        // The nearest outside vertex overall, when in v's class, is also the nearest of the class.
        const bool same = any.index >= 0 && class_[static_cast<std::size_t>(any.index)] == class_[v];
        const KdTree::Hit own = same ? any : class_nearest(class_[v], points_[v], outside, cap2);
        class_radius2_[v] = 0.25 * own.dist2;  // the cap when nothing outside is nearer
        all_radius2_[v] = 0.25 * any.dist2;
    }
}

bool SurfaceModel::is_neighbor(std::int32_t a, std::int32_t b) const {
    const auto r = topology_.vertex_neighbors.row(static_cast<std::size_t>(a));
    return std::binary_search(r.begin(), r.end(), b);
}

std::int32_t SurfaceModel::walk_nearest(const Vec3& x, std::int32_t start, std::int32_t cls) const {
    std::int32_t cur = start;
    double best = norm2(x - points_[static_cast<std::size_t>(start)]);
    // (distance, index) decreases strictly at every step, so the walk ends.
    for (;;) {
        std::int32_t next = cur;
        for (std::int32_t j : topology_.vertex_neighbors.row(static_cast<std::size_t>(cur))) {
            if (cls >= 0 && class_[static_cast<std::size_t>(j)] != cls) continue;
            const double d = norm2(x - points_[static_cast<std::size_t>(j)]);
            if (d < best || (d == best && j < next)) best = d, next = j;
        }
        if (next == cur) return cur;
        cur = next;
    }
}

std::int32_t SurfaceModel::nearest_original(const Vec3& x, std::int32_t hint, bool same_kind) const {
    if (points_.empty()) return -1;
    const bool valid_hint = hint >= 0 && static_cast<std::size_t>(hint) < points_.size();
    if (!valid_hint) return all_tree_.nearest(x).index;
    // A hint without faces has no one-ring to walk and no tree holds it: it answers for itself.
    if (topology_.vertex_faces.row(static_cast<std::size_t>(hint)).empty()) return hint;
    const std::int32_t cls = same_kind ? class_[static_cast<std::size_t>(hint)] : -1;
    const auto ask_tree = [&] {
        const auto any = [](std::int32_t) { return true; };
        return (cls >= 0 ? class_nearest(cls, x, any, std::numeric_limits<double>::infinity()) : all_tree_.nearest(x)).index;
    };
    // A hint far from x would make a long walk: ask the tree.
    const double far = kFarHint * (reach_[static_cast<std::size_t>(hint)] + scale_[static_cast<std::size_t>(hint)]);
    if (norm2(x - points_[static_cast<std::size_t>(hint)]) > far * far) return ask_tree();
    const std::int32_t c = walk_nearest(x, hint, cls);
    const double d2 = norm2(x - points_[static_cast<std::size_t>(c)]);
    const double r2 = cls >= 0 ? class_radius2_[static_cast<std::size_t>(c)] : all_radius2_[static_cast<std::size_t>(c)];
    if (d2 < r2) return c;
    return ask_tree();
}

// ---------------------------------------------------------------------------
// Surface evaluation

Frame SurfaceModel::plain_frame(std::size_t k) const { return make_frame(points_[k], Vec3{0, 0, 1}); }

std::array<double, 2> SurfaceModel::parameters(std::int32_t k, const Vec3& x) const {
    const Frame& f = frame(k);
    const Vec3 d = x - f.origin;
    return {dot(d, f.t1), dot(d, f.t2)};
}

// The point of patch p vertically (along its normal) above or below x.
Vec3 SurfaceModel::patch_point(const Patch& p, const Vec3& x) const {
    const double e[3] = {x[0] - p.frame.origin[0], x[1] - p.frame.origin[1], x[2] - p.frame.origin[2]};
    double r[3];
    point_above(p, e, r);
    return {r[0], r[1], r[2]};
}

Vec3 SurfaceModel::patch_normal(const Patch& p, const Vec3& x) const {
    const Frame& f = p.frame;
    const Vec3 d = x - f.origin;
    const double u = dot(d, f.t1), v = dot(d, f.t2);
    const double wu = 2 * p.a * u + p.b * v, wv = p.b * u + 2 * p.c * v;
    return normalized(f.normal - wu * f.t1 - wv * f.t2);
}

// Sector patch of a Feature/Corner vertex for the tangent direction (u, v):
// the fan face whose projected wedge contains it, else the face nearest in angle.
std::int32_t SurfaceModel::patch_for_direction(std::int32_t k, double u, double v) const {
    const auto ks = static_cast<std::size_t>(k);
    if (sector_count_[ks] == 0) return -1;
    if (sector_count_[ks] == 1 || (u == 0 && v == 0)) return patch_begin_[ks];
    const auto row = topology_.vertex_faces.row(ks);
    const auto base = static_cast<std::size_t>(topology_.vertex_faces.offsets[ks]);
    const double len = std::hypot(u, v);
    std::size_t best = 0;
    double best_cos = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < row.size(); ++i) {
        std::int32_t a, b;
        corner_of(&oriented_[3 * static_cast<std::size_t>(row[i])], k, a, b);
        const auto pa = parameters(k, points_[static_cast<std::size_t>(a)]),
                   pb = parameters(k, points_[static_cast<std::size_t>(b)]);
        if (cross2(pa[0], pa[1], pb[0], pb[1]) > 0 && cross2(pa[0], pa[1], u, v) >= 0 && cross2(u, v, pb[0], pb[1]) >= 0)
            return patch_begin_[ks] + slot_sector_[base + i];
        const double la = std::hypot(pa[0], pa[1]), lb = std::hypot(pb[0], pb[1]);
        if (!(la > 0 && lb > 0)) continue;
        const double mx = pa[0] / la + pb[0] / lb, my = pa[1] / la + pb[1] / lb, ml = std::hypot(mx, my);
        const double c = ml > 0 ? (mx * u + my * v) / (ml * len) : -2.0;
        if (c > best_cos) best_cos = c, best = i;
    }
    return patch_begin_[ks] + slot_sector_[base + best];
}

// Eq. 13 around patch `patch` at x (a point on that patch): the inverse squared
// distance blend of the points (or normals) above x on the blend set.
Vec3 SurfaceModel::blend(std::int32_t patch, const Vec3& x, bool normal, double inv_h2) const {
    const auto row = blend_.row(static_cast<std::size_t>(patch));
    Vec3 sum{0, 0, 0};
    double weights = 0;
    for (std::int32_t q : row) {
        const Patch& p = patches_[static_cast<std::size_t>(q)];
        const double d2 = norm2(x - p.frame.origin) * inv_h2;
        if (d2 == 0 && q == patch) return normal ? patch_normal(p, x) : x;  // at the vertex: exact interpolation
        const double w = 1.0 / (d2 + kBlendEps);
        // Points: accumulate offsets from x, so the own patch (offset 0) keeps x exactly at its vertex.
        const Vec3 value = normal ? patch_normal(p, x) : (q == patch ? Vec3{0, 0, 0} : patch_point(p, x) - x);
        sum = sum + w * value;
        weights += w;
    }
    if (normal) return normalized(sum);
    return x + (1.0 / weights) * sum;
}

Vec3 SurfaceModel::surface_point(std::int32_t k, double u, double v) const {
    const Frame& f = frame(k);
    Vec3 q;
    for (int c = 0; c < 3; ++c) q[c] = f.origin[c] + (u * f.t1[c] + v * f.t2[c]);
    const std::int32_t p = patch_for_direction(k, u, v);
    if (p < 0) return q;
    const double h = edge_scale(k);
    return blend(p, patch_point(patches_[static_cast<std::size_t>(p)], q), false, 1.0 / (h * h));
}

Vec3 SurfaceModel::patch_surface_point(std::int32_t k, double u, double v) const {
    const Frame& f = frame(k);
    Vec3 q;
    for (int c = 0; c < 3; ++c) q[c] = f.origin[c] + (u * f.t1[c] + v * f.t2[c]);
    const std::int32_t p = patch_for_direction(k, u, v);
    return p < 0 ? q : patch_point(patches_[static_cast<std::size_t>(p)], q);
}

void SurfaceModel::surface_points(std::int32_t k, const double* us, const double* vs, int m, Vec3* out) const {
    constexpr int kLanes = 16;
    const auto ks = static_cast<std::size_t>(k);
    if (m > kLanes || kind_[ks] != SurfaceVertexKind::Smooth || sector_count_[ks] != 1) {
        for (int i = 0; i < m; ++i) out[i] = surface_point(k, us[i], vs[i]);
        return;
    }
    // surface_point's operations, lane by lane: the point on k's own patch,
    // then eq. 13 over the blend set, which all points share.
    const std::int32_t patch = patch_begin_[ks];
    const Patch& own = patches_[static_cast<std::size_t>(patch)];
    const Frame& f = own.frame;  // == frame(k) for a Smooth k
    const double h = edge_scale(k), inv_h2 = 1.0 / (h * h);
    double x[3][kLanes], sum[3][kLanes], weights[kLanes];
    bool at_vertex[kLanes];
#pragma omp simd
    for (int i = 0; i < m; ++i) {
        double q[3];
        for (int c = 0; c < 3; ++c) q[c] = f.origin[c] + (us[i] * f.t1[c] + vs[i] * f.t2[c]);
        const double d[3] = {q[0] - f.origin[0], q[1] - f.origin[1], q[2] - f.origin[2]};
        double r[3];
        point_above(own, d, r);
        for (int c = 0; c < 3; ++c) x[c][i] = r[c];
        for (int c = 0; c < 3; ++c) sum[c][i] = 0;
        weights[i] = 0;
        at_vertex[i] = false;
    }
    for (std::int32_t q : blend_.row(static_cast<std::size_t>(patch))) {
        const Patch& p = patches_[static_cast<std::size_t>(q)];
        const Frame& g = p.frame;
        if (q == patch) {  // the own patch: x itself (offset 0), and exact at the vertex
#pragma omp simd
            for (int i = 0; i < m; ++i) {
                const double e[3] = {x[0][i] - g.origin[0], x[1][i] - g.origin[1], x[2][i] - g.origin[2]};
                const double d2 = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) * inv_h2;
                at_vertex[i] = at_vertex[i] || d2 == 0;
                weights[i] += 1.0 / (d2 + kBlendEps);
            }
            continue;
        }
#pragma omp simd
        for (int i = 0; i < m; ++i) {
            const double e[3] = {x[0][i] - g.origin[0], x[1][i] - g.origin[1], x[2][i] - g.origin[2]};
            const double d2 = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) * inv_h2;
            const double wt = 1.0 / (d2 + kBlendEps);
            double r[3];
            point_above(p, e, r);
            for (int c = 0; c < 3; ++c) sum[c][i] = sum[c][i] + wt * (r[c] - x[c][i]);
            weights[i] += wt;
        }
    }
    for (int i = 0; i < m; ++i) {
        if (at_vertex[i]) {
            out[i] = {x[0][i], x[1][i], x[2][i]};
            continue;
        }
        const double s = 1.0 / weights[i];
        for (int c = 0; c < 3; ++c) out[i][c] = x[c][i] + s * sum[c][i];
    }
}

void SurfaceModel::patch_surface_grid(std::int32_t k, const double* us, int nu, const double* vs, int nv, Vec3* out) const {
    const auto ks = static_cast<std::size_t>(k);
    if (kind_[ks] != SurfaceVertexKind::Smooth || sector_count_[ks] != 1) {
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j) out[i * nv + j] = patch_surface_point(k, us[i], vs[j]);
        return;
    }
    // A Smooth vertex's frame is its patch's frame: patch_point of the plane
    // point, inlined with the same operations, over a whole row at once.
    const Patch& p = patches_[static_cast<std::size_t>(patch_begin_[ks])];
    const Frame& f = p.frame;
    for (int i = 0; i < nu; ++i) {
        const double u = us[i];
        Vec3* row = out + static_cast<std::ptrdiff_t>(i) * nv;
#pragma omp simd
        for (int j = 0; j < nv; ++j) {
            const double v = vs[j];
            double d[3], r[3];
            for (int c = 0; c < 3; ++c) d[c] = (f.origin[c] + (u * f.t1[c] + v * f.t2[c])) - f.origin[c];
            point_above(p, d, r);
            for (int c = 0; c < 3; ++c) row[j][c] = r[c];
        }
    }
}

Vec3 SurfaceModel::surface_normal(std::int32_t k, double u, double v) const {
    const Frame& f = frame(k);
    if (u == 0 && v == 0) return f.normal;
    Vec3 q;
    for (int c = 0; c < 3; ++c) q[c] = f.origin[c] + (u * f.t1[c] + v * f.t2[c]);
    const std::int32_t p = patch_for_direction(k, u, v);
    if (p < 0) return f.normal;
    const double h = edge_scale(k);
    return blend(p, patch_point(patches_[static_cast<std::size_t>(p)], q), true, 1.0 / (h * h));
}

Vec3 SurfaceModel::face_normal(std::int32_t f) const {
    const Vec3& n = face_unit_[static_cast<std::size_t>(f)];
    return flipped_[static_cast<std::size_t>(f)] ? -1.0 * n : n;
}

}  // namespace dmo
