// dmo_bench: throughput of dmo::optimize on generated meshes (Google Benchmark).
//
// Meshes (generated in-process, fixed seed, tests/support/test_meshes.hpp):
//   tet: unit cube, n^3 cells, Kuhn subdivision (6 tets per cell), interior
//        vertices jittered by up to 0.35 of the spacing; (n+1)^3 vertices.
//   tri: unit square, n^2 cells split into 2 triangles, interior vertices
//        jittered by up to 0.35 of the spacing; (n+1)^2 vertices.
// Options: the defaults except max_iterations = 1 (one sweep), boundary Fixed
// for tets (the default Slide for triangles), and `threads` as named.
//
// One benchmark iteration = one dmo::optimize call on a fresh copy of the mesh
// (the copy is not timed; manual timing around optimize()). Counters:
//   vertex_updates/s  report.vertex_updates per second of the whole call (set-up + 1 sweep)
//   sweep_updates/s   report.vertex_updates per second of the sweep alone (call - setup)
//   setup_ms          time of optimize() with max_iterations = 0 (topology, roles, colouring)
//   sweep_ms          mean call time - setup_ms: the time of one sweep
//   peak_B/elem       extra peak RSS (VmHWM after the call - VmRSS before it, after
//                     malloc_trim and a reset of VmHWM) per element: the optimizer's working memory
//   proc_peak_MiB     VmHWM of the process after the call (includes the mesh and its pristine copy)
//   vertices, elements, min_before, min_after, inverted_before
//
// Sizes: about 10k and 100k vertices by default; pass --dmo_large (or set
// DMO_BENCH_LARGE=1) to add about 1M vertices. All other arguments go to
// Google Benchmark (e.g. --benchmark_filter=Tet, --benchmark_format=json).
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "dmo/mesh.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "support/test_meshes.hpp"

namespace {

constexpr double kJitter = 0.35;
constexpr unsigned kSeed = 12345;

enum class Kind { Tet, Tri };

// One cached mesh (the most recently generated one): the thread-count and
// fast-path variants of a size reuse it.
struct Cached {
    Kind kind = Kind::Tet;
    int n = -1;
    dmo::Mesh mesh;
};
std::unique_ptr<Cached> g_cache;

const dmo::Mesh& mesh_for(Kind kind, int n) {
    if (!g_cache || g_cache->kind != kind || g_cache->n != n) {
        g_cache.reset();  // free the previous mesh before building the next one
        auto c = std::make_unique<Cached>();
        c->kind = kind;
        c->n = n;
        c->mesh = kind == Kind::Tet ? dmo::test::jittered_tet_cube(n, kJitter, kSeed)
                                    : dmo::test::jittered_square(n, kJitter, /*quads=*/false, kSeed);
        g_cache = std::move(c);
    }
    return g_cache->mesh;
}

// Value of a "Name:   123 kB" line of /proc/self/status, in bytes (0 if unavailable).
double proc_status_bytes(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::size_t len = std::strlen(key);
    while (std::getline(in, line))
        if (line.compare(0, len, key) == 0 && line.size() > len && line[len] == ':')
            return std::strtod(line.c_str() + len + 1, nullptr) * 1024.0;
    return 0;
}

// Resets VmHWM to the current RSS (Linux >= 4.0: "5" > /proc/self/clear_refs).
bool reset_peak_rss() {
    std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
    if (!f) return false;
    const bool ok = std::fputs("5", f) >= 0;
    return std::fclose(f) == 0 && ok;
}

dmo::OptimizeOptions options_for(Kind kind, int threads, bool fast_path) {
    dmo::OptimizeOptions o;  // defaults, except:
    o.max_iterations = 1;
    if (kind == Kind::Tet) o.boundary = dmo::BoundaryMode::Fixed;
    o.threads = threads;
    o.fast_path = fast_path;
    return o;
}

double min_quality(const dmo::Mesh& mesh) {
    const std::vector<double> q = dmo::element_qualities(mesh, dmo::Metric::MeanRatio);
    return dmo::summarize(q).min;
}

void run_optimize_bench(benchmark::State& state, Kind kind, int n, int threads, bool fast_path) {
    const dmo::Mesh& pristine = mesh_for(kind, n);
    const dmo::OptimizeOptions options = options_for(kind, threads, fast_path);
    const double elements =
        static_cast<double>(pristine.count_of(kind == Kind::Tet ? dmo::ElementType::Tetrahedron : dmo::ElementType::Triangle));

    // Set-up cost alone: the same call with no sweep (best of 3 on small meshes).
    double setup = 1e300;
    for (int r = 0; r < (pristine.points.size() < 200000 ? 3 : 1); ++r) {
        dmo::Mesh m = pristine;
        dmo::OptimizeOptions o0 = options;
        o0.max_iterations = 0;
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(dmo::optimize(m, o0));
        setup = std::min(setup, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }

    double total_seconds = 0, updates = 0, peak_extra = -1, proc_peak = 0, min_after = 0;
    std::int64_t calls = 0;
    std::size_t inverted_before = 0;
    for (auto _ : state) {
        dmo::Mesh m = pristine;
        const bool first = calls == 0;
        double rss_before = 0;
        if (first) {
            malloc_trim(0);
            rss_before = proc_status_bytes("VmRSS");
            if (!reset_peak_rss()) rss_before = -1;
        }
        const auto t0 = std::chrono::steady_clock::now();
        const dmo::OptimizeReport report = dmo::optimize(m, options);
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        state.SetIterationTime(dt);
        if (first) {
            proc_peak = proc_status_bytes("VmHWM");
            if (rss_before >= 0) peak_extra = proc_peak - rss_before;
            min_after = min_quality(m);
            inverted_before = report.inverted_before;
        }
        total_seconds += dt;
        updates += static_cast<double>(report.vertex_updates);
        ++calls;
    }
    const double per_call = total_seconds / static_cast<double>(calls);
    const double sweep = std::max(per_call - setup, 1e-12);
    state.counters["vertex_updates/s"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
    state.counters["sweep_updates/s"] = updates / static_cast<double>(calls) / sweep;
    state.counters["setup_ms"] = setup * 1e3;
    state.counters["sweep_ms"] = sweep * 1e3;
    if (peak_extra >= 0) state.counters["peak_B/elem"] = peak_extra / elements;
    state.counters["proc_peak_MiB"] = proc_peak / (1024.0 * 1024.0);
    state.counters["vertices"] = static_cast<double>(pristine.points.size());
    state.counters["elements"] = elements;
    state.counters["min_before"] = min_quality(pristine);
    state.counters["min_after"] = min_after;
    state.counters["inverted_before"] = static_cast<double>(inverted_before);
    state.SetLabel(std::string(kind == Kind::Tet ? "tet" : "tri") + (fast_path ? " fast" : " general") +
                   (peak_extra < 0 ? " (VmHWM not resettable)" : ""));
}

// Grid cells per axis for about 10k / 100k / 1M vertices.
constexpr int kTetN[] = {21, 46, 99};     // (n+1)^3 = 10648, 103823, 1000000
constexpr int kTriN[] = {99, 315, 999};   // (n+1)^2 = 10000, 99856, 1000000

void register_all(bool large) {
    const int sizes = large ? 3 : 2;
    for (int s = 0; s < sizes; ++s)
        for (int threads : {1, 2}) {
            const int nt = kTetN[s], nr = kTriN[s];
            benchmark::RegisterBenchmark(("tet_sweep/n:" + std::to_string(nt) + "/threads:" + std::to_string(threads)).c_str(),
                                         [=](benchmark::State& st) { run_optimize_bench(st, Kind::Tet, nt, threads, true); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
            benchmark::RegisterBenchmark(("tri_sweep/n:" + std::to_string(nr) + "/threads:" + std::to_string(threads)).c_str(),
                                         [=](benchmark::State& st) { run_optimize_bench(st, Kind::Tri, nr, threads, true); })
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    // Fast (algebraic mean-ratio kernel) vs general (reference) path on the same ~10k-vertex mesh, 1 thread.
    for (bool fast : {true, false}) {
        const std::string tag = fast ? "fast" : "general";
        benchmark::RegisterBenchmark(("tet_path/n:" + std::to_string(kTetN[0]) + "/" + tag).c_str(),
                                     [=](benchmark::State& st) { run_optimize_bench(st, Kind::Tet, kTetN[0], 1, fast); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
    for (bool fast : {true, false}) {
        const std::string tag = fast ? "fast" : "general";
        benchmark::RegisterBenchmark(("tri_path/n:" + std::to_string(kTriN[0]) + "/" + tag).c_str(),
                                     [=](benchmark::State& st) { run_optimize_bench(st, Kind::Tri, kTriN[0], 1, fast); })
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
    bool large = false;
    if (const char* env = std::getenv("DMO_BENCH_LARGE")) large = std::strcmp(env, "") != 0 && std::strcmp(env, "0") != 0;
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (i > 0 && std::strcmp(argv[i], "--dmo_large") == 0) {
            large = true;
            continue;
        }
        args.push_back(argv[i]);
    }
    int n = static_cast<int>(args.size());
    args.push_back(nullptr);
    register_all(large);
    benchmark::Initialize(&n, args.data());
    if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;
    benchmark::AddCustomContext("dmo_bench.sizes", large ? "10k,100k,1M vertices" : "10k,100k vertices (--dmo_large adds 1M)");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
