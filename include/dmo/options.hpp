#pragma once
// The optimizer's options, described once: name, default, valid range and help
// of each. OptimizeOptions takes its defaults from here; the command line, the
// JSON report, the Python keywords and the library's range checks are generated
// from it (dmo/option_fields.hpp binds the entries to OptimizeOptions' members).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace dmo {

enum class OptionType {
    Integer,
    Real,
    Flag,  ///< bool
    Text,  ///< parsed by its users: metric, boundary mode, given surface
};

struct OptionSpec {
    std::string_view name = {};  ///< OptimizeOptions member and Python keyword
    std::string_view key = {};   ///< key in the JSON report's "options"
    std::string_view flag = {};  ///< command-line option ("" = library and Python only); a Flag's turns its default off
    OptionType type = OptionType::Real;
    double value = 0;         ///< default (Integer, Real, Flag)
    double lo = 0, hi = 0;    ///< valid range, inclusive (Integer, Real)
    std::string_view help = {};  ///< what it does; numbers get " (default V<default_note>)" appended
    std::string_view default_note = {};  ///< e.g. ": four grid levels" in "(default 3: four grid levels)"
    std::string_view flag_help = {};     ///< a Flag's command-line help (its flag says the opposite of `help`)
    std::string_view text = {};          ///< Text default, as the command line spells it
    bool python = true;                  ///< a keyword of dmo.optimize
};

// In the order of `dmo optimize --help`.
inline constexpr std::array kOptions{
    OptionSpec{.name = "boundary", .key = "boundary", .flag = "--boundary", .type = OptionType::Text,
               .help = "Boundary vertices: 'slide' (default) along the boundary curve, the estimated boundary "
                       "surface and its feature curves, corners fixed; or 'fixed'",
               .text = "slide"},
    OptionSpec{.name = "metric", .key = "metric", .flag = "--metric", .type = OptionType::Text,
               .help = "Quality metric: mean_ratio (default), min_angle, radius_ratio, condition, scaled_jacobian",
               .text = "mean_ratio"},
    OptionSpec{.name = "max_iterations", .key = "iterations", .flag = "--iterations", .type = OptionType::Integer,
               .value = 100, .lo = 0, .hi = 1e6, .help = "Maximum number of sweeps"},
    OptionSpec{.name = "grid", .key = "grid", .flag = "--grid", .type = OptionType::Integer, .value = 8, .lo = 3, .hi = 64,
               .help = "Candidates per axis n"},
    OptionSpec{.name = "depth", .key = "depth", .flag = "--depth", .type = OptionType::Integer, .value = 3, .lo = 0,
               .hi = 30,  // the grid is below rounding long before
               .help = "Grid shrinks per vertex update, n_greedy of Algorithm 1", .default_note = ": four grid levels"},
    OptionSpec{.name = "tolerance", .key = "tolerance", .flag = "--tolerance", .type = OptionType::Real, .value = 1e-4,
               .lo = 0, .hi = 1e3, .help = "Stop when no vertex moves more than this times its local edge length"},
    OptionSpec{.name = "stall_sweeps", .key = "stall_sweeps", .flag = "--stall-sweeps", .type = OptionType::Integer,
               .value = 3, .lo = 1, .hi = 1e6,
               .help = "Stop after this many sweeps without a gain in minimum (over elements that can change) or mean "
                       "quality"},
    OptionSpec{.name = "min_improvement", .key = "min_improvement", .flag = "--min-improvement", .type = OptionType::Real,
               .value = 0, .lo = 0, .hi = 1e3, .help = "A vertex moves only if its quality rises by more than this",
               .default_note = ": any improvement"},
    OptionSpec{.name = "focus", .key = "focus", .flag = "--focus", .type = OptionType::Real, .value = 0.1, .lo = 0, .hi = 1e3,
               .help = "After the first sweep, optimise only vertices whose quality is below the current minimum plus this",
               .default_note = "; 0 = every vertex in every sweep"},
    OptionSpec{.name = "polish_sweeps", .key = "polish_sweeps", .flag = "--polish", .type = OptionType::Integer,
               .value = 2, .lo = 0, .hi = 1000,
               .help = "Sweeps after the max-min sweeps that raise the whole distribution: each vertex minimises the sum "
                       "of 1/quality^3 (2D: 1/quality) over its elements; no element below the 1st percentile gets worse and none falls "
                       "below it (none with --min-improvement)",
               .default_note = "; 0 = none"},
    OptionSpec{.name = "max_recenters", .key = "max_recenters", .flag = "--max-recenters", .type = OptionType::Integer,
               .value = 4, .lo = 0, .hi = 1000, .help = "Border re-centrings allowed per vertex update"},
    OptionSpec{.name = "feature_angle", .key = "feature_angle", .flag = "--feature-angle", .type = OptionType::Real,
               .value = 40, .lo = 0, .hi = 180,
               .help = "Angle in degrees between adjacent boundary segment or face normals above which an edge is a "
                       "feature and a boundary vertex a corner"},
    OptionSpec{.name = "surface", .key = "surface", .flag = "--surface", .type = OptionType::Text,
               .help = "Exact surface of a surface mesh: plane:px,py,pz,nx,ny,nz | sphere:cx,cy,cz,r | "
                       "cylinder:px,py,pz,ax,ay,az,r",
               .python = false},  // a GivenSurface (any projector) in the library
    OptionSpec{.name = "surface_tolerance", .key = "surface_tolerance", .flag = "--surface-tolerance",
               .type = OptionType::Real, .value = 0.15, .lo = 1e-12, .hi = 1e3,
               .help = "Surface meshes: sliding vertices, their new faces and the input vertices stay within this "
                       "fraction of the local edge length of the input surface, both ways, densely measured"},
    OptionSpec{.name = "surface_tolerance_diagonal", .key = "surface_tolerance_diagonal",
               .flag = "--surface-tolerance-diagonal", .type = OptionType::Real, .value = 1.5e-3, .lo = 1e-15, .hi = 1e3,
               .help = "... and at most this fraction of the bounding-box diagonal"},
    OptionSpec{.name = "boundary_offset", .key = "boundary_offset", .flag = "--boundary-offset", .type = OptionType::Flag,
               .value = 0,
               .help = "Tet boundaries: after their search on the estimated surface, the worst boundary vertices are also "
                       "searched along its normal within the boundary tolerance (trades distance to the input surface for "
                       "quality); false keeps boundary vertices on the estimated surface and flat faces exactly flat",
               .flag_help = "Tet boundaries: let the worst boundary vertices also move along the surface normal, within the "
                            "boundary tolerance (by default they stay on the estimated surface and flat faces stay exactly "
                            "flat)"},
    OptionSpec{.name = "boundary_tolerance", .key = "boundary_tolerance", .flag = "--boundary-tolerance",
               .type = OptionType::Real, .value = 0.6, .lo = 1e-12, .hi = 1e3,
               .help = "The same for the boundary surface of tet meshes with --boundary slide"},
    OptionSpec{.name = "boundary_tolerance_diagonal", .key = "boundary_tolerance_diagonal",
               .flag = "--boundary-tolerance-diagonal", .type = OptionType::Real, .value = 3e-3, .lo = 1e-15, .hi = 1e3,
               .help = "... and its bound as a fraction of the bounding-box diagonal"},
    OptionSpec{.name = "hausdorff", .key = "hausdorff", .flag = "--hausdorff", .type = OptionType::Real, .value = 0,
               .lo = 0, .hi = 1e300,
               .help = "Absolute bound, in mesh units, on the distance between the input and the output surface (or tet "
                       "boundary and material interfaces), both ways, beside the relative bounds",
               .default_note = ": only the relative bounds"},
    OptionSpec{.name = "min_feature_edges", .key = "min_feature_edges", .flag = "--min-feature-edges",
               .type = OptionType::Integer, .value = 40, .lo = 0, .hi = 1e9,
               .help = "Detected shallow feature groups with fewer edges are noise, not features"},
    OptionSpec{.name = "threads", .key = "threads", .flag = "--threads", .type = OptionType::Integer, .value = 0, .lo = 0,
               .hi = 4096, .help = "Worker threads", .default_note = " = all cores"},
    OptionSpec{.name = "initial_scale", .key = "initial_scale", .type = OptionType::Real, .value = 0.5, .lo = 1e-6, .hi = 10,
               .help = "Initial grid half-extent as a fraction of the one-ring extent"},
    OptionSpec{.name = "fast_path", .key = "fast_path", .type = OptionType::Flag, .value = 1,
               .help = "Algebraic mean-ratio kernels (tets, planar and surface triangles); false = general path"},
    OptionSpec{.name = "active_set", .key = "active_set", .type = OptionType::Flag, .value = 1,
               .help = "Re-optimise only vertices whose one-ring moved (exact)"},
};

/// The entry called `name`; at compile time a missing name does not compile.
constexpr const OptionSpec& option_spec(std::string_view name) {
    for (const OptionSpec& spec : kOptions)
        if (spec.name == name) return spec;
    throw "no such option";  // not a constant expression: an unknown name is a compile error
}

/// The default of a number or bool option, as its member type (OptimizeOptions' initialisers).
template <class T>
consteval T option_default(std::string_view name) {
    const OptionSpec& spec = option_spec(name);
    constexpr OptionType type = std::is_same_v<T, bool> ? OptionType::Flag
                                : std::is_integral_v<T> ? OptionType::Integer
                                                        : OptionType::Real;
    if (spec.type != type) throw "option type and member type differ";
    return static_cast<T>(spec.value);
}

/// A number as the help and the messages spell it: 100, 0.15, 1e-4, 1.5e-3, 1e6.
std::string format_option_value(double value);

/// The help text with the default: "Candidates per axis n (default 8)". Text
/// options say their default in their help; bools end in "(default true)".
std::string option_help(const OptionSpec& spec);

/// Empty when `value` is within the spec's range (NaN is not), otherwise
/// "must be within [lo, hi] (got value)", for the caller to prefix the name it knows.
std::optional<std::string> option_range_error(const OptionSpec& spec, double value);

}  // namespace dmo
