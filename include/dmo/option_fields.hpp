#pragma once
// The entries of the option table (dmo/options.hpp) bound to the members of
// OptimizeOptions, for the code that reads or sets options by their entry: the
// command line, the JSON report, the Python keywords and the range checks.
#include <string>
#include <variant>

#include "dmo/optimize.hpp"
#include "dmo/options.hpp"

namespace dmo {

using OptionMember = std::variant<int OptimizeOptions::*, double OptimizeOptions::*, bool OptimizeOptions::*>;

struct OptionField {
    std::string_view name;
    OptionMember member;
};

/// Every Integer, Real and Flag entry of kOptions, by name.
inline constexpr OptionField kOptionFields[] = {
    {"max_iterations", &OptimizeOptions::max_iterations},
    {"grid", &OptimizeOptions::grid},
    {"depth", &OptimizeOptions::depth},
    {"tolerance", &OptimizeOptions::tolerance},
    {"stall_sweeps", &OptimizeOptions::stall_sweeps},
    {"min_improvement", &OptimizeOptions::min_improvement},
    {"focus", &OptimizeOptions::focus},
    {"max_recenters", &OptimizeOptions::max_recenters},
    {"polish_sweeps", &OptimizeOptions::polish_sweeps},
    {"feature_angle", &OptimizeOptions::feature_angle},
    {"surface_tolerance", &OptimizeOptions::surface_tolerance},
    {"surface_tolerance_diagonal", &OptimizeOptions::surface_tolerance_diagonal},
    {"boundary_offset", &OptimizeOptions::boundary_offset},
    {"boundary_tolerance", &OptimizeOptions::boundary_tolerance},
    {"boundary_tolerance_diagonal", &OptimizeOptions::boundary_tolerance_diagonal},
    {"hausdorff", &OptimizeOptions::hausdorff},
    {"min_feature_edges", &OptimizeOptions::min_feature_edges},
    {"threads", &OptimizeOptions::threads},
    {"initial_scale", &OptimizeOptions::initial_scale},
    {"fast_path", &OptimizeOptions::fast_path},
    {"active_set", &OptimizeOptions::active_set},
};

/// The member of a number or bool entry (nullptr for Text entries).
constexpr const OptionMember* option_member(const OptionSpec& spec) {
    for (const OptionField& field : kOptionFields)
        if (field.name == spec.name) return &field.member;
    return nullptr;
}

namespace detail {
// The index of spec's member in kOptionFields (its size when it has none). An
// index, not a pointer: with UBSan, GCC does not take a comparison of a
// pointer into a static table against null as a constant expression.
constexpr std::size_t field_index(const OptionSpec& spec) {
    std::size_t i = 0;
    while (i < std::size(kOptionFields) && kOptionFields[i].name != spec.name) ++i;
    return i;
}
constexpr OptionType member_type(const OptionMember& m) {
    return m.index() == 0 ? OptionType::Integer : m.index() == 1 ? OptionType::Real : OptionType::Flag;
}
// Each number and bool entry has exactly one member of its type, and each member an entry.
consteval bool fields_match_table() {
    std::size_t numbers = 0;
    for (const OptionSpec& spec : kOptions) {
        if (spec.type == OptionType::Text) continue;
        ++numbers;
        const std::size_t i = field_index(spec);
        if (i == std::size(kOptionFields) || member_type(kOptionFields[i].member) != spec.type) return false;
    }
    return numbers == std::size(kOptionFields);
}
// Names, report keys and flags are unique.
consteval bool table_unique() {
    for (std::size_t i = 0; i < kOptions.size(); ++i)
        for (std::size_t j = i + 1; j < kOptions.size(); ++j)
            if (kOptions[i].name == kOptions[j].name || kOptions[i].key == kOptions[j].key ||
                (!kOptions[i].flag.empty() && kOptions[i].flag == kOptions[j].flag))
                return false;
    return true;
}
}  // namespace detail
static_assert(detail::fields_match_table(), "kOptionFields and kOptions disagree");
static_assert(detail::table_unique(), "an option name, report key or flag is used twice");

/// The value of a number or bool entry, as a double.
double option_value(const OptimizeOptions& o, const OptionSpec& spec);

/// The value of a Text entry as the report and the command line spell it:
/// the metric's name ("user" for a user metric), "slide" or "fixed", the given
/// surface's description or "estimated".
std::string option_text(const OptimizeOptions& o, const OptionSpec& spec);

/// Every number within its entry's range, or an OptionError naming the option
/// ("grid must be within [3, 64] (got 1)").
void check_option_ranges(const OptimizeOptions& o);

}  // namespace dmo
