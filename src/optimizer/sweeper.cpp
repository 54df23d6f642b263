#include "optimizer/sweeper.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "optimizer/evaluators.hpp"
#include "optimizer/fast_mean_ratio.hpp"
#include "optimizer/fast_surface_mean_ratio.hpp"
#include "optimizer/polish_evaluator.hpp"
#include "optimizer/vertex_update.hpp"

namespace dmo {
namespace {

const UserMetric* user_metric(const OptimizeOptions& o) { return o.user_metric ? &o.user_metric : nullptr; }

std::vector<std::uint8_t> changeable_elements(const Problem& p) {
    std::vector<std::uint8_t> changeable(p.topology.element_count(), 0);
    for (std::size_t e = 0; e < changeable.size(); ++e)
        for (std::int32_t v : p.topology.element(e)) changeable[e] |= p.movable[static_cast<std::size_t>(v)];
    return changeable;
}

// Marks the movable vertices of inverted elements (clears the others).
void mark_tangled(const Problem& p, const std::vector<double>& q, std::vector<std::atomic<std::uint8_t>>& tangled) {
    for (auto& t : tangled) t.store(0, std::memory_order_relaxed);
    for (std::size_t e = 0; e < q.size(); ++e) {
        if (q[e] > 0) continue;
        for (std::int32_t vi : p.topology.element(e)) {
            const auto v = static_cast<std::size_t>(vi);
            if (p.movable[v]) tangled[v].store(1, std::memory_order_relaxed);
        }
    }
}

MoveRecord record_of(const Problem& p, std::int32_t v) {
    const auto i = static_cast<std::size_t>(v);
    return {v, p.mesh.points[i], p.roles.curves.position.empty() ? 0.0 : p.roles.curves.position[i].s,
            p.nearest.empty() ? 0 : p.nearest[i]};
}

void restore(Problem& p, const MoveRecord& r) {
    const auto i = static_cast<std::size_t>(r.vertex);
    p.mesh.points[i] = r.position;
    if (!p.roles.curves.position.empty()) p.roles.curves.position[i].s = r.curve_s;
    if (!p.nearest.empty()) p.nearest[i] = r.nearest;
}

}  // namespace

Sweeper::Sweeper(Problem& problem, std::vector<double>& q, int threads)
    : p_(problem), q_(q), threads_(threads), changeable_(changeable_elements(problem)), active_(problem.mesh.points.size()),
      tangled_(problem.mesh.points.size()),
      untangle_(problem.options.metric, user_metric(problem.options), &problem.local_length, &problem.box),
      vertex_q_(problem.mesh.points.size(), -std::numeric_limits<double>::infinity()),
      focus_below_(std::numeric_limits<double>::infinity()), offset_below_(std::numeric_limits<double>::infinity()),
      moved_flag_(problem.mesh.points.size(), 0), dirty_(problem.topology.element_count(), 0),
      touched_flag_(problem.mesh.points.size(), 0), due_(problem.colors.size()), logs_(static_cast<std::size_t>(threads)) {
    for (std::size_t v = 0; v < active_.size(); ++v) active_[v].store(p_.movable[v], std::memory_order_relaxed);
    incidences_per_vertex_ = static_cast<double>(p_.topology.vertex_elements.items.size()) /
                             static_cast<double>(std::max<std::size_t>(1, p_.mesh.points.size()));
}

void Sweeper::run(OptimizeReport& report) {
    const OptimizeOptions& o = p_.options;
    // The algebraic fast path serves the default metric on every mesh: volume kinds, triangles and quads.
    const bool fast = o.fast_path && !o.user_metric && o.metric == Metric::MeanRatio;
    const Topology& t = p_.topology;
    if (fast && t.only(ElementType::Tetrahedron)) run_with(FastMeanRatioEvaluator<ElementType::Tetrahedron>{}, report);
    else if (fast && t.only(ElementType::Triangle) && p_.frame.planar) run_with(FastMeanRatioEvaluator<ElementType::Triangle>{}, report);
    else if (fast && t.only(ElementType::Triangle)) run_with(FastSurfaceMeanRatioEvaluator{}, report);
    else if (fast && t.dimension == 3) run_with(CornerMeanRatioEvaluator<3>{}, report);
    else if (fast) run_with(CornerMeanRatioEvaluator<2>{}, report);
    else run_with(GeneralEvaluator(o.metric, user_metric(o)), report);
    polish(report);
}

void Sweeper::polish(OptimizeReport& report) {
    const OptimizeOptions& o = p_.options;
    // Not while elements are inverted, after a guard violation, with no sweeps
    // allowed, or when moves must raise the vertex quality (the polish keeps it).
    if (o.polish_sweeps <= 0 || inverted_now_ > 0 || report.stop_reason.rfind("result guard", 0) == 0 ||
        o.max_iterations == 0 || o.min_improvement > 0)
        return;
    const bool fast = o.fast_path && !o.user_metric && o.metric == Metric::MeanRatio;
    const Topology& t = p_.topology;
    if (fast && t.only(ElementType::Tetrahedron)) return polish_with(FastPolishEvaluator<3, false>{}, report);
    if (fast && t.dimension == 3) return polish_with(FastPolishEvaluator<3, true>{}, report);
    if (fast && t.only(ElementType::Triangle) && p_.frame.planar) return polish_with(FastPolishEvaluator<2, false>{}, report);
    if (fast) return polish_with(FastPolishEvaluator<2, true>{}, report);
    polish_with(PolishEvaluator(o.metric, user_metric(o)), report);
}

template <class Evaluator>
void Sweeper::polish_with(Evaluator prototype, OptimizeReport& report) {
    const OptimizeOptions& o = p_.options;
    // The 1st percentile is protected: below it no element gets worse, none falls below it.
    std::vector<double> sorted(q_);
    const auto rank = static_cast<std::ptrdiff_t>(0.01 * static_cast<double>(sorted.size()));
    std::nth_element(sorted.begin(), sorted.begin() + rank, sorted.end());
    prototype.set_level(sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(rank)]);
    focus_below_ = std::numeric_limits<double>::infinity();
    offset_below_ = -std::numeric_limits<double>::infinity();  // on the surface only
    for (std::size_t v = 0; v < active_.size(); ++v) active_[v].store(p_.movable[v], std::memory_order_relaxed);
    for (int k = 1; k <= o.polish_sweeps; ++k) {
        const auto sweep_start = std::chrono::steady_clock::now();
        const int sweep = report.iterations + 1;
        const std::size_t due = select_due();
        const SweepCounts counts = sweep_colours(sweep, prototype, threads_for(due));
        refresh_qualities(counts.moved);
        for (std::int32_t e : dirty_list_) dirty_[static_cast<std::size_t>(e)] = 0;
        const SweepQuality now = sweep_quality(q_, changeable_);
        if (const std::string violation = kept_or_undone(now); !violation.empty()) {
            report.warnings.push_back("result guard: polish sweep " + std::to_string(k) + " undone (" + violation + ")");
            break;
        }
        record(sweep, now, counts, sweep_start, report);
        if (counts.moved == 0) break;
    }
}

template <class Evaluator>
void Sweeper::run_with(const Evaluator& prototype, OptimizeReport& report) {
    const OptimizeOptions& o = p_.options;
    const SweepQuality start = sweep_quality(q_, changeable_);
    double last_min = start.changeable_min, last_mean = start.mean;
    if (o.focus > 0) offset_below_ = start.changeable_valid_min + o.focus;
    inverted_now_ = start.inverted;
    min_now_ = start.min;
    int stalled = 0;
    report.stop_reason = "iteration cap";
    for (int sweep = 1; sweep <= o.max_iterations; ++sweep) {
        const auto sweep_start = std::chrono::steady_clock::now();
        const std::size_t due = select_due();
        const SweepCounts counts = sweep_colours(sweep, prototype, threads_for(due));
        const bool all_changed = refresh_qualities(counts.moved);
        const SweepQuality now = sweep_quality(q_, changeable_);
        if (const std::string violation = kept_or_undone(now); !violation.empty()) {
            report.warnings.push_back("result guard: sweep " + std::to_string(sweep) + " undone (" + violation + ")");
            report.stop_reason = "result guard: " + violation + " (that sweep undone)";
            break;
        }
        refresh_focus(sweep, all_changed, now);
        const SweepRecord rec = record(sweep, now, counts, sweep_start, report);
        if (rec.max_relative_move <= o.tolerance) {
            report.stop_reason = "converged: no vertex moved more than the tolerance";
            break;
        }
        // Stalled: the changeable minimum did not rise, the mean barely, and no element was untangled.
        const bool no_gain = now.changeable_min <= last_min && rec.mean_quality - last_mean < o.tolerance &&
                             now.inverted >= inverted_now_;
        inverted_now_ = now.inverted;
        min_now_ = std::max(min_now_, now.min);
        stalled = no_gain ? stalled + 1 : 0;
        last_min = std::max(last_min, now.changeable_min);
        last_mean = std::max(last_mean, rec.mean_quality);
        if (stalled >= o.stall_sweeps) {
            report.stop_reason = "stalled: minimum and mean quality stopped improving";
            break;
        }
    }
}

int Sweeper::threads_for(std::size_t due) const {
    // Each colour ends at a barrier: with little work per colour the barriers
    // cost more than the work, and far more when another process holds a core
    // (a thread waits for one that is not running). Such sweeps run on one
    // thread; the result is the same.
    constexpr std::size_t kWorkPerColour = 64;
    return due < kWorkPerColour * std::max<std::size_t>(1, p_.colors.size()) ? 1 : threads_;
}

std::size_t Sweeper::select_due() {
    // Tangled vertices are marked while inverted elements remain (and cleared once none do).
    if (inverted_now_ > 0 || was_tangled_) mark_tangled(p_, q_, tangled_);
    untangle_.set_floor(min_now_);
    was_tangled_ = inverted_now_ > 0;
    // Each colour's vertices inside the focus band (fixed for the sweep), and the
    // tangled ones; whether one is active is asked when it is reached, as
    // earlier colours may wake it. A vertex left out by the focus stays active.
    std::size_t due = 0;
    for (std::size_t gi = 0; gi < p_.colors.size(); ++gi) {
        auto& list = due_[gi];
        list.clear();
        for (std::int32_t v : p_.colors[gi]) {
            const auto i = static_cast<std::size_t>(v);
            if (vertex_q_[i] < focus_below_ || tangled_[i].load(std::memory_order_relaxed)) {
                list.push_back(v);
                due += !p_.options.active_set || active_[i].load(std::memory_order_relaxed);
            }
        }
    }
    return due;
}

template <class Evaluator>
Sweeper::SweepCounts Sweeper::sweep_colours(int sweep, const Evaluator& prototype, int sweep_threads) {
    const bool use_active = p_.options.active_set;
    std::size_t updates = 0, moved = 0;
    double max_move = 0;
    for (auto& log : logs_) log.clear();  // every thread's, also of threads this sweep does not use
    // One parallel region per sweep; the implicit barrier after each colour
    // keeps colours apart (vertices of one colour never read each other).
#pragma omp parallel num_threads(sweep_threads) reduction(+ : updates, moved) reduction(max : max_move)
    {
        Evaluator eval = prototype;
        UntanglingEvaluator<ResultBox> untangle = untangle_;
        UpdateScratch scratch;
        std::vector<MoveRecord>& log = logs_[static_cast<std::size_t>(omp_get_thread_num())];
        for (std::size_t gi = 0; gi < due_.size(); ++gi) {
            // Symmetric sweeps: colours forward, then backward.
            const auto& group = due_[sweep % 2 == 1 ? gi : due_.size() - 1 - gi];
            // Guided: each thread starts on a long run of the colour (its own part of the
            // spatially ordered mesh, so the threads share few cache lines), and the runs
            // shrink to single vertices at the end (balance; focused sweeps have few).
#pragma omp for schedule(guided, 1)
            for (std::int64_t i = 0; i < static_cast<std::int64_t>(group.size()); ++i) {
                const std::int32_t v = group[static_cast<std::size_t>(i)];
                if (use_active && !active_[v].load(std::memory_order_relaxed)) continue;
                active_[v].store(0, std::memory_order_relaxed);
                ++updates;
                const MoveRecord before = record_of(p_, v);
                bool untangling = false;
                if (tangled_[static_cast<std::size_t>(v)].load(std::memory_order_relaxed)) {
                    untangle.gather(p_.topology, p_.mesh.points, v, p_.frame.normal, element_normals(p_));
                    untangling = untangle.inverted_here() > 0;
                }
                const double move = untangling ? update_vertex(p_, v, untangle, scratch, offset_below_)
                                               : update_vertex(p_, v, eval, scratch, offset_below_);
                if (move <= 0) continue;
                log.push_back(before);
                ++moved;
                moved_flag_[v] = 1;
                max_move = std::max(max_move, move);
                active_[v].store(1, std::memory_order_relaxed);
                for (std::int32_t w : p_.topology.vertex_neighbors.row(v))
                    if (p_.movable[w]) {
                        active_[w].store(1, std::memory_order_relaxed);
                        if (untangling) tangled_[w].store(1, std::memory_order_relaxed);
                    }
            }
        }
    }
    return {updates, moved, max_move};
}

bool Sweeper::refresh_qualities(std::size_t moved) {
    // Only the elements of vertices that moved change (lists, so that a
    // focused sweep costs what it touches, not the mesh size); when most
    // of the mesh moved (a first sweep), every element is evaluated again:
    // listing them would cost more than the evaluations it saves.
    dirty_list_.clear();
    const bool all_changed = static_cast<double>(moved) * incidences_per_vertex_ >= 0.25 * static_cast<double>(q_.size());
    if (all_changed) {
        std::fill(moved_flag_.begin(), moved_flag_.end(), std::uint8_t{0});
        update_all_qualities(p_, q_);
        return true;
    }
    for (std::size_t v = 0; v < moved_flag_.size(); ++v) {
        if (!moved_flag_[v]) continue;
        moved_flag_[v] = 0;
        for (std::int32_t e : p_.topology.vertex_elements.row(v))
            if (!dirty_[static_cast<std::size_t>(e)]) dirty_[static_cast<std::size_t>(e)] = 1, dirty_list_.push_back(e);
    }
    update_qualities(p_, q_, dirty_list_);
    return false;
}

void Sweeper::refresh_focus(int sweep, bool all_changed, const SweepQuality& now) {
    if (p_.options.focus > 0) {
        const auto refresh = [&](std::size_t v) {
            double vq = std::numeric_limits<double>::infinity();
            for (std::int32_t e : p_.topology.vertex_elements.row(v)) vq = std::min(vq, q_[static_cast<std::size_t>(e)]);
            vertex_q_[v] = vq;
        };
        if (sweep == 1 || all_changed) {
            // Only movable vertices are ever asked (the colours hold no others).
            for (std::size_t v = 0; v < vertex_q_.size(); ++v)
                if (p_.movable[v]) refresh(v);
        } else {
            // The vertices of the changed elements, each once.
            touched_.clear();
            for (std::int32_t e : dirty_list_)
                for (std::int32_t vi : p_.topology.element(static_cast<std::size_t>(e))) {
                    const auto v = static_cast<std::size_t>(vi);
                    if (!touched_flag_[v]) touched_flag_[v] = 1, touched_.push_back(v);
                }
            for (std::size_t v : touched_) refresh(v), touched_flag_[v] = 0;
        }
        // Inverted elements are untangled apart from the band: it starts at the valid minimum.
        focus_below_ = now.changeable_valid_min + p_.options.focus;
        offset_below_ = focus_below_;
    }
    for (std::int32_t e : dirty_list_) dirty_[static_cast<std::size_t>(e)] = 0;
}

std::string Sweeper::kept_or_undone(const SweepQuality& now) {
    std::string violation = guard_violation(p_.mesh.points, logs_, p_.box, now.inverted, inverted_now_, now.min, min_now_);
    if (!violation.empty()) undo_sweep();
    return violation;
}

SweepRecord Sweeper::record(int sweep, const SweepQuality& now, const SweepCounts& counts,
                            std::chrono::steady_clock::time_point start, OptimizeReport& report) {
    SweepRecord rec{sweep, now.min, now.mean, counts.updates, counts.moved, counts.max_move, 0.0};
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    report.vertex_updates += rec.updates;
    report.iterations = sweep;
    report.history.push_back(rec);
    if (p_.options.progress) p_.options.progress(sweep, rec.min_quality, rec.mean_quality);
    return rec;
}

void Sweeper::undo_sweep() {
    for (const auto& log : logs_)
        for (const MoveRecord& r : log) restore(p_, r);
    update_all_qualities(p_, q_);
}

}  // namespace dmo
