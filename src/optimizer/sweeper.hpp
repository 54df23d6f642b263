#pragma once
// The sweeps of the optimisation: which vertices are due (the active set, the
// focus band, tangled vertices), the colours processed in parallel, the
// elements to evaluate again (dirty lists), the result guard and the stopping
// rule. The evaluator is chosen once per run.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "dmo/optimize.hpp"
#include "optimizer/problem.hpp"
#include "optimizer/problem_qualities.hpp"
#include "optimizer/result_guard.hpp"
#include "optimizer/untangling_evaluator.hpp"

namespace dmo {

class Sweeper {
public:
    /// `q`: the qualities of the problem's elements at the current positions;
    /// kept up to date by the sweeps.
    Sweeper(Problem& problem, std::vector<double>& q, int threads);

    /// Sweeps until convergence, a stall, the iteration cap or a result-guard
    /// violation (that sweep undone); fills the report's iterations, updates,
    /// history, stop reason and warnings.
    void run(OptimizeReport& report);

private:
    struct SweepCounts {
        std::size_t updates = 0, moved = 0;
        double max_move = 0;
    };

    template <class Evaluator>
    void run_with(const Evaluator& prototype, OptimizeReport& report);
    /// The polish sweeps (polish_evaluator.hpp) after the max-min sweeps.
    void polish(OptimizeReport& report);
    template <class Evaluator>
    void polish_with(Evaluator prototype, OptimizeReport& report);
    /// The threads a sweep with `due` active vertices runs on.
    int threads_for(std::size_t due) const;
    /// Lists each colour's due vertices for this sweep; returns how many are active.
    std::size_t select_due();
    template <class Evaluator>
    SweepCounts sweep_colours(int sweep, const Evaluator& prototype, int sweep_threads);
    /// Evaluates the elements of the moved vertices again; whether all were.
    bool refresh_qualities(std::size_t moved);
    /// The per-vertex qualities the focus band reads, and the band itself.
    void refresh_focus(int sweep, bool all_changed, const SweepQuality& now);
    void undo_sweep();
    /// The result guard on a finished sweep: "" when it holds, else the violation (the sweep undone).
    std::string kept_or_undone(const SweepQuality& now);
    /// A kept sweep into the report (history, updates, progress callback).
    SweepRecord record(int sweep, const SweepQuality& now, const SweepCounts& counts,
                       std::chrono::steady_clock::time_point start, OptimizeReport& report);

    Problem& p_;
    std::vector<double>& q_;
    int threads_;
    /// Progress is judged on the elements a move can change: those with a movable vertex.
    std::vector<std::uint8_t> changeable_;
    /// active[v]: v or a vertex of its one-ring moved since v was last optimised.
    std::vector<std::atomic<std::uint8_t>> active_;
    /// Vertices with an inverted (or NaN) element, scored by the untangling objective.
    std::vector<std::atomic<std::uint8_t>> tangled_;
    UntanglingEvaluator<ResultBox> untangle_;  ///< the prototype each thread copies
    bool was_tangled_ = false;
    std::size_t inverted_now_ = 0;
    double min_now_ = 0;
    /// Focus (after the first sweep): only vertices whose quality is below
    /// this (the valid minimum + options.focus) are optimised.
    std::vector<double> vertex_q_;
    double focus_below_;
    /// Tet boundaries: the search along the normal is for vertices below this.
    double offset_below_;
    std::vector<std::uint8_t> moved_flag_, dirty_, touched_flag_;
    std::vector<std::int32_t> dirty_list_;
    std::vector<std::size_t> touched_;
    std::vector<std::vector<std::int32_t>> due_;       ///< per colour
    std::vector<std::vector<MoveRecord>> logs_;        ///< per thread: the sweep's moves
    double incidences_per_vertex_ = 0;
};

}  // namespace dmo
