// The optimisation driver: set-up (orientation, topology, vertex roles,
// colouring), then sweeps over the colours until convergence.
#include "dmo/optimize.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>
#include <type_traits>

#include "dmo/error.hpp"
#include "dmo/option_fields.hpp"
#include "dmo/quality.hpp"
#include "mesh/mesh_utils.hpp"
#include "mesh/spatial_order.hpp"
#include "mesh/surface_orientation.hpp"
#include "mesh/topology.hpp"
#include "mesh/vec.hpp"
#include "optimizer/candidate_spaces.hpp"
#include "optimizer/evaluators.hpp"
#include "optimizer/fast_mean_ratio.hpp"
#include "optimizer/fast_surface_mean_ratio.hpp"
#include "optimizer/surface_roles.hpp"
#include "optimizer/untangling_evaluator.hpp"
#include "optimizer/vertex_roles.hpp"
#include "optimizer/vertex_search.hpp"
#include "parallel/coloring.hpp"
#include "parallel/thread_count.hpp"

namespace dmo {
namespace {

// Orthonormal in-plane axes with e1 x e2 = n; exact for axis-aligned planes.
std::array<Vec3, 2> plane_axes(const Vec3& n) {
    if (n[0] == 0 && n[1] == 0) return {Vec3{1, 0, 0}, Vec3{0, n[2] > 0 ? 1.0 : -1.0, 0}};
    const Vec3 helper = std::abs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 e1 = normalized(cross(helper, n));
    return {e1, cross(n, e1)};
}

// Where every vertex must stay: finite and inside the input's bounding box
// enlarged by a margin. A move outside is refused; a sweep that still breaks
// the result guard (this box, the inverted count, the minimum) is undone from
// its move log.
struct ResultBox {
    Vec3 lo{}, hi{};
    bool contains(const Vec3& p) const {
        for (int k = 0; k < 3; ++k)
            if (!(p[k] >= lo[k] && p[k] <= hi[k])) return false;  // NaN fails too
        return true;
    }
};

ResultBox result_box(const std::vector<Vec3>& points) {
    ResultBox box;
    std::tie(box.lo, box.hi) = bounding_box(points);
    const double margin = 0.01 * norm(box.hi - box.lo);
    for (int k = 0; k < 3; ++k) box.lo[k] -= margin, box.hi[k] += margin;
    return box;
}

struct Context {
    Mesh& mesh;
    const OptimizeOptions& options;
    MeshFrame frame;
    Topology topology;
    VertexRoles roles;
    std::array<Vec3, 2> axes2{};
    std::vector<double> local_length;  ///< mean distance to the one-ring at the start
    /// Largest distance to the one-ring at the start: a candidate grid never
    /// spans more than kReach times it, however far the one-ring has spread
    /// (a folded vertex must not be able to walk away step by step).
    std::vector<double> input_reach;
    ResultBox box;
    SearchParams search;
    std::unique_ptr<SurfaceModel> model;  ///< estimated surface (surface meshes, sliding tet boundaries)
    std::vector<std::int32_t> nearest;    ///< per vertex: its nearest original vertex on the model
    std::unique_ptr<SurfaceGuard> guard;  ///< keeps sliding vertices near the input surface
    /// Surface meshes: each element's input normal (in the internal orientation);
    /// orientation (folding) is judged against it, not against a vertex normal
    /// that averages across a crease.
    std::vector<Vec3> element_normal;
    /// Tet boundaries: the search along the normal is for vertices below this
    /// quality (the focus band above the current minimum; infinity without focus).
    double offset_below = std::numeric_limits<double>::infinity();
};



// The share of the distance tolerances the surface guard checks its sample points against.
constexpr double kGuardBudget = 1.0 / 3.0;

// Candidate grids span at most this many times a vertex's input one-ring reach.
constexpr double kReach = 2.0;

double capped(const Context& c, std::int32_t v, double extent) {
    return std::min(extent, kReach * c.input_reach[static_cast<std::size_t>(v)]);
}

const std::vector<Vec3>* normals(const Context& c) { return c.element_normal.empty() ? nullptr : &c.element_normal; }


template <int D>
FlatSpace<D> flat_space(const Context& c, std::int32_t v, const std::array<Vec3, D>& axes) {
    FlatSpace<D> space;
    space.origin = c.mesh.points[v];
    space.axes = axes;
    for (std::int32_t w : c.topology.vertex_neighbors.row(v)) {
        const Vec3 d = c.mesh.points[w] - space.origin;
        for (int k = 0; k < D; ++k) space.extents[k] = std::max(space.extents[k], std::abs(dot(d, axes[k])));
    }
    for (int k = 0; k < D; ++k) space.extents[k] = capped(c, v, space.extents[k]);
    return space;
}

GivenSurfaceSpace given_surface_space(const Context& c, std::int32_t v) {
    GivenSurfaceSpace space;
    space.surface = c.options.surface.get();
    space.origin = c.mesh.points[v];
    space.axes = plane_axes(c.options.surface->normal(space.origin));
    for (std::int32_t w : c.topology.vertex_neighbors.row(v)) {
        const Vec3 d = c.mesh.points[w] - space.origin;
        for (int k = 0; k < 2; ++k) space.extents[k] = std::max(space.extents[k], std::abs(dot(d, space.axes[k])));
    }
    for (int k = 0; k < 2; ++k) space.extents[k] = capped(c, v, space.extents[k]);
    return space;
}

// Per-thread buffers of a vertex update.
struct UpdateScratch {
    SearchScratch search;
    SurfaceGuard::Fan fan;
};

EstimatedSurfaceSpace estimated_surface_space(const Context& c, std::int32_t v, const SurfaceGuard::Fan& fan) {
    EstimatedSurfaceSpace space;
    space.model = c.model.get();
    space.guard = c.guard.get();
    space.fan = &fan;
    space.vertex = v;
    space.k = c.nearest[v];
    space.p0 = c.model->parameters(space.k, c.mesh.points[v]);
    const Frame& f = c.model->frame(space.k);
    for (std::int32_t w : c.topology.vertex_neighbors.row(v)) {
        const Vec3 d = c.mesh.points[w] - c.mesh.points[v];
        space.extents[0] = std::max(space.extents[0], std::abs(dot(d, f.t1)));
        space.extents[1] = std::max(space.extents[1], std::abs(dot(d, f.t2)));
    }
    for (int k = 0; k < 2; ++k) space.extents[k] = capped(c, v, space.extents[k]);
    return space;
}

CurveSpace curve_space(Context& c, std::int32_t v) {
    const CurvePosition& pos = c.roles.curves.position[v];
    CurveSpace space;
    space.curve = &c.roles.curves.curves[static_cast<std::size_t>(pos.curve)];
    space.s = pos.s;
    for (std::int32_t w : c.topology.vertex_neighbors.row(v))
        space.reach = std::max(space.reach, norm(c.mesh.points[w] - c.mesh.points[v]));
    space.reach = capped(c, v, space.reach);
    return space;
}

// Whether a search result is worth the move (options.min_improvement).
template <int D, class Evaluator>
bool moves(const Context& c, const SearchResult<D>& r, const Evaluator& eval) {
    if constexpr (std::is_same_v<Evaluator, UntanglingEvaluator<ResultBox>>) return r.improved;  // scores, not qualities
    return r.improved && (c.options.min_improvement <= 0 ||
                          eval.to_quality(r.quality) - eval.to_quality(r.start_quality) > c.options.min_improvement);
}

// Moves v to an improving search result; returns the move relative to the
// local edge length (0 when the vertex stays).
template <int D, class Evaluator>
double accept(Context& c, std::int32_t v, const SearchResult<D>& r, const Evaluator& eval) {
    if (!moves(c, r, eval) || !c.box.contains(r.position)) return 0.0;
    const double move = norm(r.position - c.mesh.points[v]) / c.local_length[v];
    c.mesh.points[v] = r.position;
    return move;
}

// Optimises one vertex in the candidate space of its role.
template <class Evaluator>
double update_vertex(Context& c, std::int32_t v, Evaluator& eval, UpdateScratch& u) {
    SearchScratch& scratch = u.search;
    const VertexRole role = c.roles.role[v];
    // The fast tet evaluator does not use the reference normal (no need to estimate one for it).
    constexpr bool normal_free = std::is_same_v<Evaluator, FastMeanRatioEvaluator<ElementType::Tetrahedron>>;
    if (role == VertexRole::Surface && !c.options.surface) {
        c.guard->prepare(v, c.mesh.points, u.fan);
        const EstimatedSurfaceSpace space = estimated_surface_space(c, v, u.fan);
        eval.gather(c.topology, c.mesh.points, v,
                    normal_free ? c.frame.normal : c.model->surface_normal(space.k, space.p0[0], space.p0[1]), normals(c));
        const auto r = search_vertex(space, eval, c.search, scratch);
        const bool moved = moves(c, r, eval);
        if (moved) c.nearest[v] = c.model->nearest_original(r.position, space.k);
        double move = accept(c, v, r, eval);
        if (c.topology.type == ElementType::Tetrahedron && c.options.boundary_offset &&
            eval.to_quality(r.quality) < c.offset_below) {
            // Then along the normal, within the guard's band: flat boundary
            // tets improve only if a vertex may leave the surface a little.
            NormalLineSpace line;
            line.guard = c.guard.get();
            if (moved) c.guard->prepare(v, c.mesh.points, u.fan);  // v has moved
            line.fan = &u.fan;
            line.vertex = v;
            line.k = c.nearest[v];
            line.origin = c.mesh.points[v];
            const auto uv = c.model->parameters(line.k, line.origin);
            line.normal = c.model->surface_normal(line.k, uv[0], uv[1]);
            line.reach = c.guard->limit(line.k) * 2.0;  // with the default initial scale 0.5, the first grid spans the guard's band
            // Unmoved, the fast tet evaluator's one-ring still holds.
            if (moved || !normal_free) eval.gather(c.topology, c.mesh.points, v, line.normal, normals(c));
            const auto rn = search_vertex(line, eval, c.search, scratch);
            move += accept(c, v, rn, eval);
        }
        return move;
    }
    if (role == VertexRole::Surface) {
        // Folding is measured against each element's input normal.
        eval.gather(c.topology, c.mesh.points, v, c.options.surface->normal(c.mesh.points[v]), normals(c));
        return accept(c, v, search_vertex(given_surface_space(c, v), eval, c.search, scratch), eval);
    }
    if (role == VertexRole::Feature || role == VertexRole::Curve) {
        // Polylines of the input (planar boundaries, surface feature lines): the
        // vertex stays exactly on the input lines. On surfaces the guard also
        // keeps its new faces near the input surface.
        GuardedCurveSpace space;
        static_cast<CurveSpace&>(space) = curve_space(c, v);
        space.guard = c.guard.get();
        space.fan = &u.fan;
        space.vertex = v;
        SearchResult<1> r;
        if (role == VertexRole::Feature) {
            c.guard->prepare(v, c.mesh.points, u.fan);
            eval.gather(c.topology, c.mesh.points, v, c.model->frame(v).normal, normals(c));
            r = search_vertex(space, eval, c.search, scratch);
        } else {
            eval.gather(c.topology, c.mesh.points, v, c.frame.normal);
            r = search_vertex(static_cast<const CurveSpace&>(space), eval, c.search, scratch);
        }
        if (moves(c, r, eval)) c.roles.curves.position[v].s = r.param[0];
        return accept(c, v, r, eval);
    }
    eval.gather(c.topology, c.mesh.points, v, c.frame.normal);
    if (c.topology.type == ElementType::Tetrahedron) {
        VolumeSpace space;
        space.origin = c.mesh.points[v];
        for (std::int32_t w : c.topology.vertex_neighbors.row(v))
            for (int k = 0; k < 3; ++k) space.extents[k] = std::max(space.extents[k], std::abs(c.mesh.points[w][k] - space.origin[k]));
        for (int k = 0; k < 3; ++k) space.extents[k] = capped(c, v, space.extents[k]);
        return accept(c, v, search_vertex(space, eval, c.search, scratch), eval);
    }
    const FlatSpace<2> flat = flat_space<2>(c, v, c.axes2);
    if (c.frame.normal[0] == 0 && c.frame.normal[1] == 0) {
        PlaneXYSpace space;
        space.origin = flat.origin;
        space.sign = c.axes2[1][1];
        space.extents = flat.extents;
        return accept(c, v, search_vertex(space, eval, c.search, scratch), eval);
    }
    return accept(c, v, search_vertex(flat, eval, c.search, scratch), eval);
}

// Normal that 2D element orientation is measured against: the plane's, or the
// given surface's at the element centroid (so folds show as negative quality).
Vec3 reference_normal(const Context& c, std::size_t element) {
    return c.element_normal.empty() ? c.frame.normal : c.element_normal[element];
}

double element_q(const Context& c, std::size_t e) {
    const int k = c.topology.nodes;
    Vec3 p[4];
    for (int j = 0; j < k; ++j) p[j] = c.mesh.points[c.topology.elements[e * static_cast<std::size_t>(k) + j]];
    const std::span<const Vec3> view(p, static_cast<std::size_t>(k));
    const Vec3 n = reference_normal(c, e);
    return c.options.user_metric ? c.options.user_metric(c.topology.type, view, n)
                                 : element_quality(c.options.metric, c.topology.type, view, n);
}

// Evaluates every element into q (sized to the element count), in place.
void update_all_qualities(const Context& c, std::vector<double>& q) {
#pragma omp parallel for schedule(static) num_threads(q.size() < 4096 ? 1 : resolve_threads(c.options.threads))
    for (std::int64_t e = 0; e < static_cast<std::int64_t>(q.size()); ++e)
        q[static_cast<std::size_t>(e)] = element_q(c, static_cast<std::size_t>(e));
}

std::vector<double> qualities(const Context& c) {
    std::vector<double> q(c.topology.element_count());
    update_all_qualities(c, q);
    return q;
}

// Recomputes the listed elements.
void update_qualities(const Context& c, std::vector<double>& q, const std::vector<std::int32_t>& elements) {
    const auto count = static_cast<std::int64_t>(elements.size());
#pragma omp parallel for schedule(static) num_threads(count < 4096 ? 1 : resolve_threads(c.options.threads))
    for (std::int64_t i = 0; i < count; ++i) {
        const auto e = static_cast<std::size_t>(elements[static_cast<std::size_t>(i)]);
        q[e] = element_q(c, e);
    }
}

// Per sweep: the minimum and mean quality of all elements and the minimum of
// those a move can change, in one pass. The sum runs in eight fixed lanes
// (vectorised, the same rounding for every thread count).
struct SweepQuality {
    double min = 0, mean = 0, changeable_min = std::numeric_limits<double>::infinity();
    /// The minimum over valid (quality > 0) elements a move can change: the
    /// focus band's base while inverted elements remain.
    double changeable_valid_min = std::numeric_limits<double>::infinity();
    std::size_t inverted = 0;  ///< elements with quality <= 0 (or NaN)
};
SweepQuality sweep_quality(const std::vector<double>& q, const std::vector<std::uint8_t>& changeable) {
    SweepQuality r;
    if (q.empty()) return r;
    constexpr std::size_t kLanes = 8;
    double lo[kLanes], sum[kLanes], movable_lo[kLanes], valid_lo[kLanes];
    std::size_t inverted[kLanes];
    for (std::size_t k = 0; k < kLanes; ++k)
        lo[k] = movable_lo[k] = valid_lo[k] = std::numeric_limits<double>::infinity(), sum[k] = 0, inverted[k] = 0;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::size_t n = q.size(), whole = n - n % kLanes;
    for (std::size_t e = 0; e < whole; e += kLanes)
        for (std::size_t k = 0; k < kLanes; ++k) {
            const double v = q[e + k];
            lo[k] = std::min(lo[k], v);
            sum[k] += v;
            movable_lo[k] = std::min(movable_lo[k], changeable[e + k] ? v : kInf);
            valid_lo[k] = std::min(valid_lo[k], changeable[e + k] && v > 0 ? v : kInf);
            inverted[k] += !(v > 0);
        }
    for (std::size_t e = whole; e < n; ++e) {
        lo[0] = std::min(lo[0], q[e]);
        sum[e - whole] += q[e];
        if (changeable[e]) movable_lo[0] = std::min(movable_lo[0], q[e]);
        if (changeable[e] && q[e] > 0) valid_lo[0] = std::min(valid_lo[0], q[e]);
        inverted[0] += !(q[e] > 0);
    }
    double total = 0;
    r.min = lo[0];
    r.changeable_min = movable_lo[0];
    for (std::size_t k = 0; k < kLanes; ++k) {
        r.min = std::min(r.min, lo[k]);
        r.changeable_min = std::min(r.changeable_min, movable_lo[k]);
        r.changeable_valid_min = std::min(r.changeable_valid_min, valid_lo[k]);
        r.inverted += inverted[k];
        total += sum[k];
    }
    r.mean = total / static_cast<double>(n);
    return r;
}

std::size_t count_inverted(const std::vector<double>& q) {
    return static_cast<std::size_t>(std::count_if(q.begin(), q.end(), [](double v) { return !(v > 0); }));
}

// Vertices with an inverted (or NaN) element are scored by the untangling objective.
// (A vertex whose neighbour's untangling move inverted one of its elements is
// marked during the sweep; each is asked whether it is still tangled when reached.)
void mark_tangled(const Context& c, const std::vector<double>& q, const std::vector<std::uint8_t>& movable,
                  std::vector<std::atomic<std::uint8_t>>& tangled) {
    for (auto& t : tangled) t.store(0, std::memory_order_relaxed);
    const auto nodes = static_cast<std::size_t>(c.topology.nodes);
    for (std::size_t e = 0; e < q.size(); ++e) {
        if (q[e] > 0) continue;
        for (std::size_t j = 0; j < nodes; ++j) {
            const auto v = static_cast<std::size_t>(c.topology.elements[e * nodes + j]);
            if (movable[v]) tangled[v].store(1, std::memory_order_relaxed);
        }
    }
}

// A vertex's state before its move in a sweep.
struct MoveRecord {
    std::int32_t vertex;
    Vec3 position;
    double curve_s;
    std::int32_t nearest;
};

MoveRecord record_of(const Context& c, std::int32_t v) {
    const auto i = static_cast<std::size_t>(v);
    return {v, c.mesh.points[i], c.roles.curves.position.empty() ? 0.0 : c.roles.curves.position[i].s,
            c.nearest.empty() ? 0 : c.nearest[i]};
}

void restore(Context& c, const MoveRecord& r) {
    const auto i = static_cast<std::size_t>(r.vertex);
    c.mesh.points[i] = r.position;
    if (!c.roles.curves.position.empty()) c.roles.curves.position[i].s = r.curve_s;
    if (!c.nearest.empty()) c.nearest[i] = r.nearest;
}

// Why a sweep's result must be undone (empty when it may stand).
std::string guard_violation(const Context& c, const std::vector<std::vector<MoveRecord>>& logs, const ResultBox& box,
                            std::size_t inverted, std::size_t inverted_before, double min, double min_before) {
    for (const auto& log : logs)
        for (const MoveRecord& r : log)
            if (!box.contains(c.mesh.points[static_cast<std::size_t>(r.vertex)]))
                return "a vertex left the input's bounding box";
    if (inverted > inverted_before) return "the number of inverted elements rose";
    // Rounding: the evaluators and the element metric may differ in the last bits.
    if (!(min >= min_before - 1e-12 * (1.0 + std::abs(min_before)))) return "the minimum quality fell";
    return {};
}

void check_mesh(const Mesh& mesh, const MeshFrame& frame, const OptimizeOptions& o) {
    if (frame.type != ElementType::Triangle && frame.type != ElementType::Quad && frame.type != ElementType::Tetrahedron)
        throw InputError(std::string("nothing to optimise: the mesh has no triangles, quads or tetrahedra (only ") +
                         element_type_name(frame.type) + " elements)");
    if (!o.user_metric && !metric_supports(o.metric, frame.type))
        throw OptionError(std::string("metric ") + metric_name(o.metric) + " is not defined for " +
                          element_type_name(frame.type) + " elements");
    if (o.surface && (frame.type == ElementType::Tetrahedron || frame.planar))
        throw OptionError("a given surface applies to surface meshes only (this mesh is " +
                          std::string(frame.planar ? "planar" : "tetrahedral") + ")");
    (void)mesh;
}

// Element volumes multiply three coordinate differences: (2e100)^3 is still finite.
void check_magnitudes(const Mesh& mesh) {
    constexpr double kMaxCoordinate = 1e100;
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
        for (double x : mesh.points[i])
            if (!(std::abs(x) <= kMaxCoordinate))
                throw InputError("vertex " + std::to_string(i + 1) + " has a coordinate of magnitude above 1e100 " +
                                 "(element volumes, products of three coordinates, would overflow)");
}

// Records the set-up phase by phase (report.setup_phases).
class PhaseClock {
public:
    explicit PhaseClock(OptimizeReport& report) : report_(report) {}
    void lap(const char* name) {
        const auto now = std::chrono::steady_clock::now();
        report_.setup_phases.emplace_back(name, std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

private:
    OptimizeReport& report_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// Surfaces: the optimizer judges folds against the input's orientation, but
// the output is measured (dmo quality, the CLI) against its own: where a
// move leaves an element folded or below the input's minimum by that measure,
// the element's vertices (and, when they are already back, its neighbours)
// go back to their input positions, until none is. Returns the output's
// element qualities by that measure (the work mesh's element order).
std::vector<double> repair_new_folds(Context& c, const std::vector<Vec3>& input_points, OptimizeReport& report) {
    Mesh& mesh = c.mesh;
    std::vector<Vec3> output_points = input_points;
    mesh.points.swap(output_points);
    const std::vector<double> q_in = element_qualities(mesh, c.frame, c.options.metric);
    mesh.points.swap(output_points);
    const double floor = *std::min_element(q_in.begin(), q_in.end());
    const auto k = static_cast<std::size_t>(c.topology.nodes);
    const auto vertex = [&](std::size_t e, std::size_t j) { return static_cast<std::size_t>(c.topology.elements[e * k + j]); };
    std::size_t restored = 0;
    // Puts every vertex of element e back; whether one was not there yet.
    const auto put_back = [&](std::size_t e) {
        bool any = false;
        for (std::size_t j = 0; j < k; ++j)
            if (mesh.points[vertex(e, j)] != input_points[vertex(e, j)]) mesh.points[vertex(e, j)] = input_points[vertex(e, j)], any = true, ++restored;
        return any;
    };
    std::vector<double> q_out;
    std::vector<std::uint8_t> widen(mesh.points.size(), 0);
    for (int round = 0; round < 100; ++round) {
        q_out = element_qualities(mesh, c.frame, c.options.metric);
        const std::size_t before = restored;
        bool any_widen = false;
        for (std::size_t e = 0; e < q_out.size(); ++e) {
            const bool new_fold = !(q_out[e] > 0) && q_in[e] > 0;
            if ((new_fold || q_out[e] < floor) && !put_back(e))
                for (std::size_t j = 0; j < k; ++j) widen[vertex(e, j)] = 1, any_widen = true;
        }
        if (any_widen)
            for (std::size_t e = 0; e < q_out.size(); ++e) {
                bool touches = false;
                for (std::size_t j = 0; j < k; ++j) touches = touches || widen[vertex(e, j)];
                if (touches) put_back(e);
            }
        std::fill(widen.begin(), widen.end(), std::uint8_t{0});
        if (restored == before) break;
    }
    if (restored > 0)
        report.warnings.push_back(std::to_string(restored) + " vertices back at their input positions: their moves left elements "
                                  "folded (or below the input's minimum) as measured on the output");
    report.inverted_before = count_inverted(q_in);  // by the output's own measure, like inverted_after
    return q_out;
}

// `element_order`: the input index of each element (renumbered() reorders
// them), for the initial_qualities and final_qualities callbacks; empty when
// their order is the input's.
// `input_vertex`: the input index of each vertex, for the surface_triangles callback.
OptimizeReport optimize_in_order(Mesh& mesh, const OptimizeOptions& options, std::chrono::steady_clock::time_point t0,
                                 OptimizeReport report, std::vector<std::int32_t> element_order,
                                 const std::vector<std::int32_t>& input_vertex) {
    PhaseClock clock(report);
    Context c{mesh, options, detect_frame(mesh), {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}};
    check_mesh(mesh, c.frame, options);
    // `mesh` is optimize()'s working copy: its tets move into the topology.
    c.topology = build_topology(c.frame.type, take_oriented_elements(mesh, c.frame), mesh.points.size());
    if (options.surface_triangles) {
        std::vector<std::int32_t> surface = surface_triangles(c.topology);
        for (std::int32_t& v : surface) v = input_vertex[static_cast<std::size_t>(v)];
        options.surface_triangles(surface);
    }
    clock.lap("topology");
    c.roles = assign_roles(mesh, c.topology, c.frame, options);
    clock.lap("roles");
    const bool surface_mesh = c.frame.type != ElementType::Tetrahedron && !c.frame.planar;
    const bool sliding_tets = c.frame.type == ElementType::Tetrahedron && options.boundary == BoundaryMode::Slide;
    if ((surface_mesh && !options.surface) || sliding_tets) {
        c.model = build_surface_model(mesh, c.topology, options);
        clock.lap("surface_model");
        const double tolerance = sliding_tets ? options.boundary_tolerance : options.surface_tolerance;
        const double diagonal = sliding_tets ? options.boundary_tolerance_diagonal : options.surface_tolerance_diagonal;
        // The guard checks sample points (vertices, edge midpoints, centroids, input vertices); points
        // between them deviate further (up to about 2.7 times where a flat triangle spans a shallow crease), so it checks against
        // part of the bound: the whole surfaces, densely measured, stay within the tolerance.
        c.guard = std::make_unique<SurfaceGuard>(mesh.points, c.model->triangles(), kGuardBudget * tolerance,
                                                 kGuardBudget * diagonal * bounding_diagonal(mesh.points), options.threads);
        clock.lap("surface_guard");
        if (surface_mesh) orient_like_model(c.topology, *c.model);
        assign_surface_roles(c.topology, *c.model, options.boundary == BoundaryMode::Fixed, c.roles);
        attach_feature_polylines(mesh, *c.model, c.roles);
        c.nearest.resize(mesh.points.size());
        std::iota(c.nearest.begin(), c.nearest.end(), 0);
        if (c.model->counts().reoriented_faces > 0)
            c.roles.warnings.push_back(std::to_string(c.model->counts().reoriented_faces) +
                                       " triangles are oriented against their neighbours; measured as reoriented");
        clock.lap("surface_roles");
    }
    // Folded-over elements are measured against their neighbours' orientation: inverted, to be untangled.
    if (surface_mesh) c.element_normal = fold_aware_normals(c.topology.elements, c.topology.nodes, mesh.points);
    const std::vector<Vec3> input_points = surface_mesh && !options.user_metric ? mesh.points : std::vector<Vec3>{};  // for the fold repair
    c.axes2 = plane_axes(c.frame.normal);
    c.search = {options.grid, options.depth, options.initial_scale, options.max_recenters};
    report.vertices = c.roles.counts;
    report.warnings = c.roles.warnings;

    std::vector<std::uint8_t> movable(mesh.points.size(), 0);
    c.local_length.assign(mesh.points.size(), 1.0);
    c.input_reach.assign(mesh.points.size(), 0.0);
    for (std::size_t v = 0; v < mesh.points.size(); ++v) {
        movable[v] = c.roles.role[v] != VertexRole::Fixed;
        const auto ring = c.topology.vertex_neighbors.row(v);
        double sum = 0, reach = 0;
        for (std::int32_t w : ring) {
            const double d = norm(mesh.points[w] - mesh.points[v]);
            sum += d;
            reach = std::max(reach, d);
        }
        if (!ring.empty() && sum > 0) c.local_length[v] = sum / static_cast<double>(ring.size());
        c.input_reach[v] = reach;
    }
    clock.lap("local_lengths");
    // The surface guard reads a guarded vertex's two-ring: no vertex there may move at the same time.
    std::vector<std::uint8_t> reads_two_ring;
    if (c.guard) {
        reads_two_ring.assign(mesh.points.size(), 0);
        for (std::size_t v = 0; v < reads_two_ring.size(); ++v)
            reads_two_ring[v] = movable[v] && ((c.roles.role[v] == VertexRole::Surface && !options.surface) ||
                                               c.roles.role[v] == VertexRole::Feature);
    }
    const auto colors = color_vertices(c.topology.vertex_neighbors, movable, reads_two_ring);
    clock.lap("coloring");
    report.colors = static_cast<int>(colors.size());
    const int threads = resolve_threads(options.threads);
    report.threads = threads;

    std::vector<double> q = qualities(c);
    // Per-element values in the input's element order, for the callbacks.
    const auto in_input_order = [&]() {
        // Scattered writes: on big meshes a cache miss each, so both threads.
        std::vector<double> input_order(q.size());
        const auto count = static_cast<std::int64_t>(q.size());
#pragma omp parallel for schedule(static) num_threads(count < 65536 ? 1 : threads)
        for (std::int64_t e = 0; e < count; ++e)
            input_order[static_cast<std::size_t>(element_order[static_cast<std::size_t>(e)])] = q[static_cast<std::size_t>(e)];
        return input_order;
    };
    if (options.initial_qualities) {
        if (element_order.size() == q.size()) options.initial_qualities(in_input_order());
        else options.initial_qualities(q);
    }
    report.inverted_before = count_inverted(q);
    // Progress is judged on the elements a move can change: those with a movable vertex.
    std::vector<std::uint8_t> changeable(c.topology.element_count(), 0);
    for (std::size_t e = 0; e < changeable.size(); ++e)
        for (int j = 0; j < c.topology.nodes; ++j)
            changeable[e] |= movable[c.topology.elements[e * static_cast<std::size_t>(c.topology.nodes) + j]];
    const SweepQuality start = sweep_quality(q, changeable);
    double last_min = start.changeable_min;
    if (options.focus > 0) c.offset_below = start.changeable_valid_min + options.focus;
    double last_mean = start.mean;
    // active[v]: v or a vertex of its one-ring moved since v was last optimised.
    std::vector<std::atomic<std::uint8_t>> active(mesh.points.size());
    for (std::size_t v = 0; v < active.size(); ++v) active[v].store(movable[v], std::memory_order_relaxed);

    const GeneralEvaluator prototype(c.frame.type, options.metric, options.user_metric ? &options.user_metric : nullptr);
    // The algebraic fast path serves the default metric on tets and on planar and surface triangles.
    const bool fast_ok = options.fast_path && !options.user_metric && options.metric == Metric::MeanRatio &&
                         (c.frame.type == ElementType::Tetrahedron || c.frame.type == ElementType::Triangle);
    const ElementType fast = fast_ok ? c.frame.type : ElementType::Point;
    // Untangling: vertices with an inverted element, marked before each sweep while any remain.
    c.box = result_box(mesh.points);
    UntanglingEvaluator<ResultBox> untangle_prototype(c.frame.type, options.metric, options.user_metric ? &options.user_metric : nullptr,
                                                 &c.local_length, &c.box);
    std::vector<std::atomic<std::uint8_t>> tangled(mesh.points.size());
    bool was_tangled = false;
    std::size_t inverted_now = report.inverted_before;
    double min_now = start.min;
    std::vector<std::vector<MoveRecord>> logs(static_cast<std::size_t>(threads));
    int stalled = 0;
    report.stop_reason = "iteration cap";
    // Focus (after the first sweep): only vertices whose quality is within
    // options.focus of the current minimum are optimised.
    std::vector<double> vertex_q(mesh.points.size(), -std::numeric_limits<double>::infinity());
    double focus_below = std::numeric_limits<double>::infinity();
    std::vector<std::uint8_t> moved_flag(mesh.points.size(), 0), dirty(c.topology.element_count(), 0);
    std::vector<std::int32_t> dirty_list;
    std::vector<std::uint8_t> touched_flag(mesh.points.size(), 0);
    std::vector<std::size_t> touched;
    const auto nodes = static_cast<std::size_t>(c.topology.nodes);
    std::vector<std::vector<std::int32_t>> candidates(colors.size());
    const double incidences_per_vertex =
        static_cast<double>(c.topology.vertex_elements.items.size()) / static_cast<double>(std::max<std::size_t>(1, mesh.points.size()));
    clock.lap("qualities");
    report.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (int sweep = 1; sweep <= options.max_iterations; ++sweep) {
        const auto sweep_start = std::chrono::steady_clock::now();
        SweepRecord rec;
        rec.sweep = sweep;
        // A vertex is due when it is inside the focus band (fixed for the sweep) and
        // active; a vertex left out by the focus stays active.
        const auto is_active = [&](std::int32_t v) {
            return !options.active_set || active[static_cast<std::size_t>(v)].load(std::memory_order_relaxed);
        };
        // Each colour's vertices inside the focus band; whether one is active is
        // asked when it is reached, as earlier colours may wake it.
        if (inverted_now > 0 || was_tangled) mark_tangled(c, q, movable, tangled);  // clears them once none remain
        untangle_prototype.set_floor(min_now);
        was_tangled = inverted_now > 0;
        std::size_t due_at_start = 0;
        for (std::size_t gi = 0; gi < colors.size(); ++gi) {
            auto& list = candidates[gi];
            list.clear();
            for (std::int32_t v : colors[gi])
                if (vertex_q[static_cast<std::size_t>(v)] < focus_below || tangled[static_cast<std::size_t>(v)].load(std::memory_order_relaxed)) {
                    list.push_back(v);
                    due_at_start += is_active(v);
                }
        }
        std::size_t updates = 0, moved = 0;
        double max_move = 0;
        // One parallel region per sweep; the implicit barrier after each colour
        // keeps colours apart (vertices of one colour never read each other).
        // A handful of updates runs on one thread: the result is the same, the barriers cost more than the work.
        const int sweep_threads = due_at_start < 16 ? 1 : threads;
        for (auto& log : logs) log.clear();  // every thread's, also of threads this sweep does not use
#pragma omp parallel num_threads(sweep_threads) reduction(+ : updates, moved) reduction(max : max_move)
        {
            GeneralEvaluator eval = prototype;
            FastMeanRatioEvaluator<ElementType::Tetrahedron> fast_tet;
            FastMeanRatioEvaluator<ElementType::Triangle> fast_tri;
            FastSurfaceMeanRatioEvaluator fast_surface;
            UntanglingEvaluator<ResultBox> untangle = untangle_prototype;
            UpdateScratch scratch;
            std::vector<MoveRecord>& log = logs[static_cast<std::size_t>(omp_get_thread_num())];
            for (std::size_t gi = 0; gi < colors.size(); ++gi) {
                // Symmetric sweeps: colours forward, then backward.
                const auto& group = candidates[sweep % 2 == 1 ? gi : colors.size() - 1 - gi];
                // Guided: each thread starts on a long run of the colour (its own part of the
                // spatially ordered mesh, so the threads share few cache lines), and the runs
                // shrink to single vertices at the end (balance; focused sweeps have few).
#pragma omp for schedule(guided, 1)
                for (std::int64_t i = 0; i < static_cast<std::int64_t>(group.size()); ++i) {
                    const std::int32_t v = group[static_cast<std::size_t>(i)];
                    if (!is_active(v)) continue;
                    active[v].store(0, std::memory_order_relaxed);
                    ++updates;
                    const MoveRecord before = record_of(c, v);
                    bool untangling = false;
                    if (tangled[static_cast<std::size_t>(v)].load(std::memory_order_relaxed)) {
                        untangle.gather(c.topology, c.mesh.points, v, c.frame.normal, normals(c));
                        untangling = untangle.inverted_here() > 0;
                    }
                    const double move = untangling ? update_vertex(c, v, untangle, scratch)
                                        : fast == ElementType::Tetrahedron ? update_vertex(c, v, fast_tet, scratch)
                                        : fast == ElementType::Triangle  ? (c.frame.planar ? update_vertex(c, v, fast_tri, scratch)
                                                                                           : update_vertex(c, v, fast_surface, scratch))
                                                                         : update_vertex(c, v, eval, scratch);
                    if (move <= 0) continue;
                    log.push_back(before);
                    ++moved;
                    moved_flag[v] = 1;
                    max_move = std::max(max_move, move);
                    active[v].store(1, std::memory_order_relaxed);
                    for (std::int32_t w : c.topology.vertex_neighbors.row(v))
                        if (movable[w]) {
                            active[w].store(1, std::memory_order_relaxed);
                            if (untangling) tangled[w].store(1, std::memory_order_relaxed);
                        }
                }
            }
        }
        rec.updates = updates;
        rec.moved = moved;
        rec.max_relative_move = max_move;
        // Only the elements of vertices that moved change (lists, so that a
        // focused sweep costs what it touches, not the mesh size); when most
        // of the mesh moved (a first sweep), every element is evaluated again:
        // listing them would cost more than the evaluations it saves.
        dirty_list.clear();
        const bool all_changed = static_cast<double>(moved) * incidences_per_vertex >= 0.25 * static_cast<double>(q.size());
        if (all_changed) {
            std::fill(moved_flag.begin(), moved_flag.end(), std::uint8_t{0});
            update_all_qualities(c, q);
        } else {
            for (std::size_t v = 0; v < moved_flag.size(); ++v) {
                if (!moved_flag[v]) continue;
                moved_flag[v] = 0;
                for (std::int32_t e : c.topology.vertex_elements.row(v))
                    if (!dirty[static_cast<std::size_t>(e)]) dirty[static_cast<std::size_t>(e)] = 1, dirty_list.push_back(e);
            }
            update_qualities(c, q, dirty_list);
        }
        SweepQuality now = sweep_quality(q, changeable);
        const std::string violation = guard_violation(c, logs, c.box, now.inverted, inverted_now, now.min, min_now);
        if (!violation.empty()) {
            for (const auto& log : logs)
                for (const MoveRecord& r : log) restore(c, r);
            update_all_qualities(c, q);
            report.warnings.push_back("result guard: sweep " + std::to_string(sweep) + " undone (" + violation + ")");
            report.stop_reason = "result guard: " + violation + " (that sweep undone)";
            break;
        }
        rec.min_quality = now.min;
        rec.mean_quality = now.mean;
        const double changeable_min = now.changeable_min;
        if (options.focus > 0) {
            const auto refresh = [&](std::size_t v) {
                double vq = std::numeric_limits<double>::infinity();
                for (std::int32_t e : c.topology.vertex_elements.row(v)) vq = std::min(vq, q[static_cast<std::size_t>(e)]);
                vertex_q[v] = vq;
            };
            if (sweep == 1 || all_changed) {
                // Only movable vertices are ever asked (the colours hold no others).
                for (std::size_t v = 0; v < vertex_q.size(); ++v)
                    if (movable[v]) refresh(v);
            } else {
                // The vertices of the changed elements, each once.
                touched.clear();
                for (std::int32_t e : dirty_list)
                    for (std::size_t j = 0; j < nodes; ++j) {
                        const auto v = static_cast<std::size_t>(c.topology.elements[static_cast<std::size_t>(e) * nodes + j]);
                        if (!touched_flag[v]) touched_flag[v] = 1, touched.push_back(v);
                    }
                for (std::size_t v : touched) refresh(v), touched_flag[v] = 0;
            }
            // Inverted elements are untangled apart from the band: it starts at the valid minimum.
            focus_below = now.changeable_valid_min + options.focus;
            c.offset_below = focus_below;
        }
        for (std::int32_t e : dirty_list) dirty[static_cast<std::size_t>(e)] = 0;
        rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sweep_start).count();
        report.vertex_updates += rec.updates;
        report.iterations = sweep;
        report.history.push_back(rec);
        if (options.progress) options.progress(sweep, rec.min_quality, rec.mean_quality);
        if (rec.max_relative_move <= options.tolerance) {
            report.stop_reason = "converged: no vertex moved more than the tolerance";
            break;
        }
        const bool no_gain = changeable_min <= last_min && rec.mean_quality - last_mean < options.tolerance &&
                             now.inverted >= inverted_now;
        inverted_now = now.inverted;
        min_now = std::max(min_now, now.min);
        stalled = no_gain ? stalled + 1 : 0;
        last_min = std::max(last_min, changeable_min);
        last_mean = std::max(last_mean, rec.mean_quality);
        if (stalled >= options.stall_sweeps) {
            report.stop_reason = "stalled: minimum and mean quality stopped improving";
            break;
        }
    }
    // Surfaces: the inverted elements as the output itself measures them (after the repair).
    std::vector<double> measured;
    if (surface_mesh && !options.user_metric) {
        measured = repair_new_folds(c, input_points, report);
        update_all_qualities(c, q);  // vertices may have gone back
    }
    const std::vector<double>& out = measured.empty() ? q : measured;
    report.inverted_after = count_inverted(out);
    for (std::size_t e = 0; e < out.size(); ++e)
        if (!(out[e] > 0)) report.inverted_elements.push_back(element_order.size() == out.size() ? static_cast<std::size_t>(element_order[e]) : e);
    std::sort(report.inverted_elements.begin(), report.inverted_elements.end());
    if (options.final_qualities) options.final_qualities(element_order.size() == q.size() ? in_input_order() : std::move(q));
    return report;
}

}  // namespace

OptimizeReport optimize(Mesh& mesh, const OptimizeOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    check_option_ranges(options);
    validate(mesh, "mesh");
    check_magnitudes(mesh);
    // Work in a cache-friendly vertex order; the caller's numbering is kept.
    const std::vector<std::int32_t> order = spatial_order(mesh.points);
    std::vector<std::int32_t> element_order;
    Mesh work = renumbered(mesh, order, &element_order);
    OptimizeReport start;
    start.setup_phases.emplace_back("validate_renumber", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    OptimizeReport report = optimize_in_order(work, options, t0, std::move(start), std::move(element_order), order);
    for (std::size_t i = 0; i < order.size(); ++i) mesh.points[static_cast<std::size_t>(order[i])] = work.points[i];
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return report;
}

}  // namespace dmo
