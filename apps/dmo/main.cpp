// dmo: command-line front end of the library.
//
// Exit codes: 0 success; 1 unexpected internal error; 2 invalid command line
// or options; 3 unreadable or invalid input mesh; 4 output could not be written.
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <optional>

#include "dmo/error.hpp"
#include "dmo/geometry_change.hpp"
#include "dmo/io.hpp"
#include "dmo/option_fields.hpp"
#include "dmo/optimize.hpp"
#include "dmo/quality.hpp"
#include "dmo/given_surface.hpp"
#include "allocator.hpp"
#include "element_kinds.hpp"
#include "paths.hpp"
#include "plot_output.hpp"
#include "report_json.hpp"
#include "suggest.hpp"

namespace {

constexpr std::size_t kPlotRows = 20, kPlotRowsMax = 200;  ///< rows of the plots' worst-elements table: default, most
constexpr int kExitInternal = 1, kExitUsage = 2, kExitInput = 3, kExitOutput = 4, kExitInverted = 5;

const char* kExitCodes =
    "Exit codes: 0 success, 1 internal error, 2 invalid command line or options,\n"
    "            3 unreadable or invalid input mesh, 4 output could not be written,\n"
    "            5 output written, but it still has inverted elements (listed).";

struct IoArgs {
    std::string input, output, format = "auto", output_format = "auto", msh_version = "4.1";
    bool binary = false;
};

void print_stats(const char* label, const dmo::QualityStats& s, int histogram_rows, std::FILE* to = stdout) {
    fmt::print(to, "{:<7} min {:.4f}  mean {:.4f}  max {:.4f}  p1 {:.4f}  p5 {:.4f}  inverted {}  ({} elements)\n", label,
               s.min, s.mean, s.max, s.percentiles.at(0).second, s.percentiles.at(1).second, s.inverted, s.count);
    if (histogram_rows <= 0) return;
    const std::size_t peak = *std::max_element(s.histogram.begin(), s.histogram.end());
    const double width = 1.0 / static_cast<double>(s.histogram.size());
    for (std::size_t b = 0; b < s.histogram.size(); ++b) {
        const int bar = peak ? static_cast<int>(40.0 * static_cast<double>(s.histogram[b]) / static_cast<double>(peak)) : 0;
        fmt::print(to, "  [{:.2f},{:.2f}{} {:>8} {}\n", static_cast<double>(b) * width, static_cast<double>(b + 1) * width,
                   b + 1 == s.histogram.size() ? "]" : ")", s.histogram[b], std::string(static_cast<std::size_t>(bar), '#'));
    }
}

// The histogram's bins are printed and reported: a bounded count.
void check_histogram(int bins) {
    if (bins < 0 || bins > 10000) throw dmo::OptionError("--histogram must be within [0, 10000] (got " + std::to_string(bins) + ")");
}

using dmo::cli::same_file;

void refuse_overwrite(const IoArgs& io) {
    if (same_file(io.input, io.output))
        throw dmo::OptionError("output '" + io.output + "' is the input file; dmo never overwrites its input");
}

dmo::WriteOptions write_options(const IoArgs& io) {
    if (io.msh_version != "4.1" && io.msh_version != "2.2")
        throw dmo::OptionError("--msh-version must be 2.2 or 4.1 (got '" + io.msh_version + "')");
    dmo::WriteOptions w;
    w.binary = io.binary;
    w.msh_version = io.msh_version;
    return w;
}

// Writes the output and warns about each data array or kept section its format cannot carry.
void write_output(const IoArgs& io, const dmo::Mesh& mesh, const dmo::WriteOptions& w, bool quiet = false) {
    const dmo::Format format = dmo::parse_format(io.output_format);
    dmo::write_mesh(io.output, mesh, format, w);
    if (quiet) return;
    for (const std::string& lost : dmo::data_left_out(mesh, io.output, format))
        fmt::print(stderr, "warning: not written to {}: {}\n", io.output == "-" ? "standard output" : io.output, lost);
}

void add_output_options(CLI::App* cmd, IoArgs& io) {
    cmd->add_option("--output-format", io.output_format, "Output format (default: from the extension)");
    cmd->add_option("--msh-version", io.msh_version, "Gmsh version to write: 4.1 (default) or 2.2");
    cmd->add_flag("--binary", io.binary, "Write the binary variant (PLY, STL, Gmsh, VTK)");
}

// One progress line on a terminal, nothing otherwise.
std::function<void(int, double, double)> progress_line(bool enabled) {
    if (!enabled || !isatty(fileno(stderr))) return {};
    return [](int sweep, double lo, double mean) {
        std::fprintf(stderr, "\rsweep %4d  min %.4f  mean %.4f", sweep, lo, mean);
        std::fflush(stderr);
    };
}

struct OptimizeArgs {
    IoArgs io;
    dmo::OptimizeOptions options;  ///< the numbers and flags, set by their options in the option table
    std::string boundary{dmo::option_spec("boundary").text}, metric{dmo::option_spec("metric").text},
        surface{dmo::option_spec("surface").text}, report, plot;
    int histogram = 10;
    bool quiet = false;
};

std::string* text_option(OptimizeArgs& a, const dmo::OptionSpec& spec) {
    if (spec.name == "boundary") return &a.boundary;
    if (spec.name == "metric") return &a.metric;
    if (spec.name == "surface") return &a.surface;
    return nullptr;
}

// Every entry of the option table that has a flag, in the table's order.
void add_table_options(CLI::App* cmd, OptimizeArgs& a) {
    for (const dmo::OptionSpec& spec : dmo::kOptions) {
        if (spec.flag.empty()) continue;
        const std::string flag(spec.flag);
        if (spec.type == dmo::OptionType::Text) {
            cmd->add_option(flag, *text_option(a, spec), dmo::option_help(spec));
            continue;
        }
        std::visit(
            [&](auto member) {
                auto& value = a.options.*member;
                if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, bool>)
                    cmd->add_flag_callback(flag, [&value, on = spec.value == 0] { value = on; }, std::string(spec.flag_help));
                else
                    cmd->add_option(flag, value, dmo::option_help(spec));
            },
            *dmo::option_member(spec));
    }
}

// The numbers' ranges, named by their flags.
void check_ranges(const dmo::OptimizeOptions& o) {
    for (const dmo::OptionSpec& spec : dmo::kOptions) {
        if (spec.flag.empty() || (spec.type != dmo::OptionType::Integer && spec.type != dmo::OptionType::Real)) continue;
        if (const auto error = dmo::option_range_error(spec, dmo::option_value(o, spec)))
            throw dmo::OptionError(std::string(spec.flag) + " " + *error);
    }
}

// Before the optimisation: the report can be written where it is asked for.
void check_report_path(const OptimizeArgs& a) {
    if (a.report.empty()) return;
    if (a.report == "-") {
        if (a.io.output == "-")
            throw dmo::OptionError("--report - and -o - would both write to standard output: send one of them to a file");
        return;
    }
    if (same_file(a.report, a.io.input))
        throw dmo::OptionError("--report '" + a.report + "' is the input file; dmo never overwrites its input");
    if (a.io.output != "-" && same_file(a.report, a.io.output))
        throw dmo::OptionError("--report '" + a.report + "' is also the output mesh (-o)");
    dmo::cli::check_writable_file("--report", a.report);
}

char** g_argv = nullptr;  ///< main's arguments (the runtime-settings restart repeats them)

// Reads the input while OpenMP starts the optimizer's worker threads: their
// creation and first scheduling take milliseconds (more on virtual machines),
// which would otherwise fall on the first parallel step of the set-up.
dmo::Mesh read_input(const IoArgs& io, int threads) {
    dmo::Mesh mesh;
    std::exception_ptr error;
#pragma omp parallel num_threads(threads > 0 ? threads : omp_get_max_threads())
    {
#pragma omp master
        try {
            mesh = dmo::read_mesh(io.input, dmo::parse_format(io.format));
        } catch (...) {
            error = std::current_exception();
        }
    }
    if (error) std::rethrow_exception(error);
    return mesh;
}

int run_optimize(const OptimizeArgs& a) {
    refuse_overwrite(a.io);
    const dmo::WriteOptions wopt = write_options(a.io);
    check_ranges(a.options);
    check_histogram(a.histogram);
    check_report_path(a);
    if (!a.plot.empty()) dmo::cli::check_plot_path(a.plot, a.io.input, {a.io.output, a.report});
    dmo::output_format(a.io.output, dmo::parse_format(a.io.output_format));  // before the work, not after it
    dmo::cli::restart_with_runtime_settings(g_argv);
    dmo::Mesh mesh = read_input(a.io, a.options.threads);
    const auto t0 = std::chrono::steady_clock::now();
    dmo::OptimizeOptions o = a.options;
    o.metric = dmo::parse_metric(a.metric);
    const dmo::MeshFrame frame = dmo::detect_frame(mesh);
    if (a.boundary == "fixed" || a.boundary == "slide")
        o.boundary = a.boundary == "fixed" ? dmo::BoundaryMode::Fixed : dmo::BoundaryMode::Slide;
    else
        throw dmo::OptionError("--boundary must be 'fixed' or 'slide' (got '" + a.boundary + "')");
    if (!a.surface.empty()) o.surface = std::make_shared<dmo::GivenSurface>(dmo::GivenSurface::parse(a.surface));
    o.progress = progress_line(!a.quiet);

    const std::vector<dmo::Vec3> input_points = mesh.points;  // for the geometry report (not a whole copy)
    dmo::OptimizeResult result = [&] {
        try {
            return dmo::optimize(mesh, o);
        } catch (const dmo::InputError& e) {
            throw dmo::InputError(a.io.input + ": " + e.what());  // name the file
        }
    }();
    const dmo::OptimizeReport& r = result.report;
    const dmo::QualityStats before = dmo::summarize(result.quality_before, a.histogram);
    // The output's element qualities (written with it): for tets and planar
    // meshes the optimizer's final values are element_qualities() of the output.
    const bool own_final = frame.volume() || frame.planar;
    std::vector<double> q_after = std::move(result.quality_after);
    if (!own_final || q_after.size() != result.quality_before.size()) q_after = dmo::element_qualities(mesh, frame, o.metric);
    // timing.seconds: everything between reading the input and writing the output.
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (o.progress) std::fprintf(stderr, "\n");
    dmo::WriteOptions w = wopt;
    w.cell_quality = dmo::all_element_qualities(mesh, frame, o.metric, q_after);  // every element's own
    w.cell_quality_name = dmo::metric_name(o.metric);
    const auto write_start = std::chrono::steady_clock::now();
    write_output(a.io, mesh, w, a.quiet);
    const auto write_end = std::chrono::steady_clock::now();

    // The report's measurements, after the output is safe.
    const dmo::QualityStats after = dmo::summarize(q_after, a.histogram);
    // Per kind: printed for meshes of several kinds, and in the report.
    using KindStats = std::vector<std::pair<dmo::ElementType, dmo::QualityStats>>;
    const bool per_kind = (!a.quiet && frame.mixed()) || !a.report.empty();
    const KindStats kinds_before = per_kind ? dmo::cli::stats_per_kind(mesh, frame, result.quality_before, a.histogram) : KindStats{};
    const KindStats kinds_after = per_kind ? dmo::cli::stats_per_kind(mesh, frame, q_after, a.histogram) : KindStats{};
    const dmo::GeometryChange geometry =
        dmo::compare_geometry(input_points, mesh, result.surface_triangles);
    const double write_seconds = std::chrono::duration<double>(write_end - write_start).count(),
                 report_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_end).count();

    if (!a.quiet) {
        // The mesh or the report may go to standard output.
        std::FILE* info = a.io.output == "-" || a.report == "-" ? stderr : stdout;
        for (const std::string& warning : r.warnings) fmt::print(stderr, "warning: {}\n", warning);
        const dmo::VertexCounts& vc = r.vertices;
        fmt::print(info, "{}: {} vertices ({} interior, {} on the boundary curve, {} on the surface, {} on feature curves, "
                   "{} corners, {} fixed), {}\n",
                   a.io.input, mesh.points.size(), vc.interior, vc.boundary_sliding, vc.surface, vc.feature, vc.corners,
                   vc.fixed + vc.user_fixed + vc.non_manifold, dmo::cli::element_count_text(mesh, frame));
        fmt::print(info, "metric: {}\n", dmo::metric_definition(o.metric));
        print_stats("before", before, 0, info);
        print_stats("after", after, 0, info);
        if (frame.mixed()) {
            for (std::size_t k = 0; k < kinds_after.size(); ++k)
                fmt::print(info, "  {:<11} min {:.4f} -> {:.4f}  mean {:.4f} -> {:.4f}  inverted {} -> {}  ({} elements)\n",
                           dmo::element_type_name(kinds_after[k].first), kinds_before[k].second.min, kinds_after[k].second.min,
                           kinds_before[k].second.mean, kinds_after[k].second.mean, kinds_before[k].second.inverted,
                           kinds_after[k].second.inverted, kinds_after[k].second.count);
        }
        fmt::print(info, "{} sweeps ({}), {} vertex updates in {:.3f} s ({:.0f} updates/s), {} threads\n", r.iterations,
                   r.stop_reason, r.vertex_updates, seconds,
                   seconds > 0 ? static_cast<double>(r.vertex_updates) / seconds : 0.0, r.threads);
        fmt::print(info, "geometry: Hausdorff distance {:.3g}, mean distance {:.3g} (of the bounding-box diagonal)",
                   geometry.hausdorff_relative(), geometry.mean_relative());
        if (geometry.relative_volume)
            fmt::print(info, ", {} change {:+.4f} %", frame.planar ? "area" : "volume", 100.0 * (*geometry.relative_volume - 1.0));
        fmt::print(info, "\nwrote {}\n", a.io.output == "-" ? "standard output" : a.io.output);
    }
    // What the output holds (surfaces: measured on the output, which the optimizer's own measure against
    // the input's orientation may not match in the last folded elements): the summary, list and exit status agree.
    const auto [remaining, ids] = dmo::cli::non_positive_elements(mesh, frame, q_after);
    if (before.inverted > 0 || !ids.empty()) {
        if (!a.quiet || !ids.empty())
            fmt::print(stderr, "{}: {} of {} inverted elements untangled", a.io.input,
                       before.inverted > ids.size() ? before.inverted - ids.size() : 0, before.inverted);
        if (!ids.empty()) {
            fmt::print(stderr, "; {} remain{} (kind and file id):", ids.size(), ids.size() == 1 ? "s" : "");
            for (std::size_t i = 0; i < std::min<std::size_t>(ids.size(), 20); ++i)
                fmt::print(stderr, "{} {}", i ? "," : "", dmo::cli::element_name(mesh, frame, remaining[i]));
            if (ids.size() > 20) fmt::print(stderr, " ... (all in the report)");
        }
        if (!a.quiet || !ids.empty()) fmt::print(stderr, "\n");
    }
    if (!a.report.empty()) {
        nlohmann::json j = dmo::cli::to_json(r);
        j["input"] = a.io.input;
        j["output"] = a.io.output;
        j["element_type"] = frame.kinds_name();
        j["element_counts"] = dmo::cli::element_counts_json(mesh, frame);
        j["metric_definition"] = dmo::metric_definition(o.metric);
        j["before"] = dmo::cli::to_json(before);
        j["after"] = dmo::cli::to_json(after);
        nlohmann::json kinds = nlohmann::json::object();
        for (std::size_t k = 0; k < kinds_after.size(); ++k)
            kinds[dmo::element_type_name(kinds_after[k].first)] = {{"before", dmo::cli::to_json(kinds_before[k].second)},
                                                                  {"after", dmo::cli::to_json(kinds_after[k].second)}};
        j["per_kind"] = kinds;
        j["options"] = dmo::cli::to_json(o);
        j["inverted"] = {{"before", before.inverted},
                         {"after", ids.size()},
                         {"untangled", before.inverted > ids.size() ? before.inverted - ids.size() : 0},
                         {"remaining_elements", ids}};  // file ids (Gmsh element tags, else 1-based places in the file)
        j["geometry"] = {{"hausdorff", geometry.hausdorff},
                         {"hausdorff_relative", geometry.hausdorff_relative()},
                         {"mean_distance_relative", geometry.mean_relative()},
                         {"max_vertex_move_relative", geometry.diagonal > 0 ? geometry.max_vertex_move / geometry.diagonal : 0.0},
                         {"bounding_box_diagonal", geometry.diagonal}};
        if (geometry.relative_volume) j["geometry"]["relative_volume"] = *geometry.relative_volume;
        // Peak resident memory of the whole command so far (reading, the input
        // positions kept for the geometry report, optimisation), per element.
        rusage usage{};
        getrusage(RUSAGE_SELF, &usage);
        const double peak_bytes = static_cast<double>(usage.ru_maxrss) * 1024.0;  // Linux: kilobytes
        j["memory"] = {{"peak_rss_bytes", peak_bytes},
                       {"peak_bytes_per_element", q_after.empty() ? 0.0 : peak_bytes / static_cast<double>(q_after.size())},
                       {"allocator", dmo::cli::allocator_name()}};
        // Throughput of the sweeps alone (set-up excluded): the kernel figure.
        double sweep_seconds = 0;
        for (const dmo::SweepRecord& sweep : r.history) sweep_seconds += sweep.seconds;
        j["timing"] = {{"seconds", seconds},
                       {"optimizer_seconds", r.seconds},
                       {"setup_seconds", r.setup_seconds},
                       {"vertex_updates", r.vertex_updates},
                       {"updates_per_second", seconds > 0 ? static_cast<double>(r.vertex_updates) / seconds : 0.0},
                       {"sweep_seconds", sweep_seconds},
                       {"sweep_updates_per_second", sweep_seconds > 0 ? static_cast<double>(r.vertex_updates) / sweep_seconds : 0.0},
                       {"write_seconds", write_seconds},
                       {"report_seconds", report_seconds}};
        const std::string text = j.dump(2) + "\n";
        if (a.report == "-") {
            if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
                throw dmo::OutputError("the report could not be written to standard output");
        } else {
            dmo::write_text_atomically(a.report, text);
        }
    }
    if (!a.plot.empty()) {
        dmo::cli::PlotData plot;
        plot.title = "dmo optimize: " + a.io.input;
        plot.metric = dmo::metric_name(o.metric);
        plot.elements = dmo::cli::element_count_text(mesh, frame);
        plot.history = r.history;
        plot.worst = dmo::cli::worst_elements(mesh, frame, q_after, result.quality_before, kPlotRows);
        plot.worst_total = plot.worst.size();
        plot.series = {{"before", result.quality_before}, {"after", q_after}};
        dmo::cli::write_plot(a.plot, plot, {mesh, frame, q_after, input_points, result.quality_before});
        if (!a.quiet) fmt::print(a.io.output == "-" || a.report == "-" ? stderr : stdout, "wrote {}\n", a.plot);
    }
    return ids.empty() ? 0 : kExitInverted;
}

}  // namespace

namespace {

struct QualityArgs {
    std::string input, format = "auto", metric = "mean_ratio", plot;
    bool json = false;
    int histogram = 10, worst = 0;
};

int run_quality(const QualityArgs& a) {
    check_histogram(a.histogram);
    if (a.worst < 0) throw dmo::OptionError("--worst must not be negative (got " + std::to_string(a.worst) + ")");
    if (!a.plot.empty()) dmo::cli::check_plot_path(a.plot, a.input);
    const dmo::Mesh mesh = dmo::read_mesh(a.input, dmo::parse_format(a.format));
    const dmo::Metric metric = dmo::parse_metric(a.metric);
    const dmo::MeshFrame frame = dmo::detect_frame(mesh);
    const std::vector<double> q = dmo::element_qualities(mesh, frame, metric);
    const dmo::QualityStats s = dmo::summarize(q, std::max(a.histogram, 1));
    std::vector<std::size_t> order(q.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    const std::size_t worst = std::min(order.size(), static_cast<std::size_t>(std::max(a.worst, 0)));
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(worst), order.end(),
                      [&](std::size_t i, std::size_t j) { return q[i] < q[j] || (q[i] == q[j] && i < j); });
    if (!a.plot.empty()) {
        dmo::cli::PlotData plot;
        plot.title = "dmo quality: " + a.input;
        plot.metric = dmo::metric_name(metric);
        plot.elements = dmo::cli::element_count_text(mesh, frame);
        const std::size_t rows = a.worst > 0 ? static_cast<std::size_t>(a.worst) : kPlotRows;
        plot.worst = dmo::cli::worst_elements(mesh, frame, q, {}, std::min(rows, kPlotRowsMax));
        plot.worst_total = std::min(rows, q.size());
        plot.series = {{"current", q}};
        dmo::cli::write_plot(a.plot, plot, {mesh, frame, q});
    }
    if (a.json) {
        nlohmann::json j = dmo::cli::to_json(s);
        j["input"] = a.input;
        j["vertices"] = mesh.points.size();
        j["element_type"] = frame.kinds_name();
        j["element_counts"] = dmo::cli::element_counts_json(mesh, frame);
        j["metric"] = dmo::metric_name(metric);
        j["metric_definition"] = dmo::metric_definition(metric);
        nlohmann::json per_kind = nlohmann::json::object();
        for (const auto& [kind, stats] : dmo::cli::stats_per_kind(mesh, frame, q, std::max(a.histogram, 1)))
            per_kind[dmo::element_type_name(kind)] = dmo::cli::to_json(stats);
        j["per_kind"] = per_kind;
        if (const auto angles = dmo::cli::dihedral_angles(mesh, frame))
            j["dihedral_angles_deg"] = {{"min", angles->min_deg}, {"max", angles->max_deg}};
        nlohmann::json list = nlohmann::json::array();
        for (std::size_t i = 0; i < worst; ++i) {
            nlohmann::json entry = dmo::cli::element_json(mesh, frame, order[i]);
            entry["quality"] = q[order[i]];
            list.push_back(entry);
        }
        j["worst"] = list;
        j["inverted_elements"] = dmo::cli::non_positive_elements(mesh, frame, q).ids;  // as the optimize report's inverted.remaining_elements
        fmt::print("{}\n", j.dump(2));
        return 0;
    }
    fmt::print("{}: {} vertices, {}\nmetric: {}\n", a.input, mesh.points.size(), dmo::cli::element_count_text(mesh, frame),
               dmo::metric_definition(metric));
    print_stats("quality", s, a.histogram);
    if (frame.mixed())
        for (const auto& [kind, stats] : dmo::cli::stats_per_kind(mesh, frame, q, std::max(a.histogram, 1)))
            print_stats(dmo::element_type_name(kind), stats, 0);
    if (const auto angles = dmo::cli::dihedral_angles(mesh, frame))
        fmt::print("dihedral angles: min {:.2f}  max {:.2f} degrees\n", angles->min_deg, angles->max_deg);
    for (std::size_t i = 0; i < worst; ++i)
        fmt::print("  {:<28} quality {:.6f}\n", dmo::cli::element_name(mesh, frame, order[i]), q[order[i]]);
    if (!a.plot.empty()) fmt::print("wrote {}\n", a.plot);
    return 0;
}

int run_convert(const IoArgs& io) {
    refuse_overwrite(io);
    const dmo::Mesh mesh = dmo::read_mesh(io.input, dmo::parse_format(io.format));
    write_output(io, mesh, write_options(io));
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    g_argv = argv;
    CLI::App app{"dmo - Discrete Mesh Optimization: topology-preserving mesh quality improvement by moving vertices"};
    app.footer(kExitCodes);
    app.set_version_flag("--version", std::string("dmo ") + DMO_VERSION);
    app.require_subcommand(1);

    OptimizeArgs opt;
    CLI::App* optimize = app.add_subcommand("optimize", "Improve element quality by moving vertices");
    optimize->add_option("input", opt.io.input, "Input mesh")->required();
    optimize->add_option("-o,--output", opt.io.output, "Output mesh (never the input)")->required();
    add_table_options(optimize, opt);
    optimize->add_option("--format", opt.io.format, "Input format (default: from the extension and content)");
    add_output_options(optimize, opt.io);
    optimize->add_option("--report", opt.report, "Write a JSON report to this file (- = standard output)");
    optimize->add_option("--histogram", opt.histogram, "Histogram bins in the report (default 10)");
    optimize->add_option("--plot", opt.plot, "Write quality plots: FILE.svg, or FILE.html with a 3D view of the worst region");
    optimize->add_flag("-q,--quiet", opt.quiet, "Print nothing but errors");

    QualityArgs qa;
    CLI::App* quality = app.add_subcommand("quality", "Print mesh quality statistics");
    quality->add_option("input", qa.input, "Input mesh")->required();
    quality->add_option("--metric", qa.metric, "Quality metric (default mean_ratio)");
    quality->add_flag("--json", qa.json, "Print JSON");
    quality->add_option("--histogram", qa.histogram, "Histogram bins (default 10)");
    quality->add_option("--worst", qa.worst, "List the N worst elements (1-based ids)");
    quality->add_option("--plot", qa.plot, "Write quality plots: FILE.svg, or FILE.html with a 3D view of the worst region");
    quality->add_option("--format", qa.format, "Input format (default: from the extension and content)");

    IoArgs conv;
    CLI::App* convert = app.add_subcommand("convert", "Convert a mesh between formats");
    convert->add_option("input", conv.input, "Input mesh")->required();
    convert->add_option("output", conv.output, "Output mesh")->required();
    convert->add_option("--format", conv.format, "Input format (default: from the extension and content)");
    add_output_options(convert, conv);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        fmt::print(stderr, "dmo: error: {}\nRun with --help for more information.\n",
                   dmo::cli::parse_error_message(app, e, argc, argv));
        return kExitUsage;
    }
    try {
        if (*optimize) return run_optimize(opt);
        if (*quality) return run_quality(qa);
        if (*convert) return run_convert(conv);
    } catch (const dmo::OptionError& e) {
        fmt::print(stderr, "dmo: error: {}\n", e.what());
        return kExitUsage;
    } catch (const dmo::InputError& e) {
        fmt::print(stderr, "dmo: error: {}\n", e.what());
        return kExitInput;
    } catch (const dmo::OutputError& e) {
        fmt::print(stderr, "dmo: error: {}\n", e.what());
        return kExitOutput;
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "dmo: error: out of memory\n");
        return kExitInternal;
    } catch (const std::exception& e) {
        fmt::print(stderr, "dmo: error: internal error: {}\n", e.what());
        return kExitInternal;
    }
    return kExitUsage;
}
