// The option table against OptimizeOptions, the library's range checks and the generated texts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "dmo/error.hpp"
#include "dmo/option_fields.hpp"
#include "dmo/optimize.hpp"
#include "optimizer/vertex_search.hpp"
#include "support/test_meshes.hpp"

namespace dmo {
namespace {

void set_value(OptimizeOptions& o, const OptionSpec& spec, double value) {
    std::visit([&](auto m) { o.*m = static_cast<std::remove_reference_t<decltype(o.*m)>>(value); }, *option_member(spec));
}

TEST(OptionTable, DefaultsAreOptimizeOptionsDefaults) {
    const OptimizeOptions o;
    for (const OptionSpec& spec : kOptions) {
        if (spec.type == OptionType::Text) {
            EXPECT_EQ(option_text(o, spec), spec.name == "surface" ? "estimated" : std::string(spec.text)) << spec.name;
        } else {
            EXPECT_EQ(option_value(o, spec), spec.value) << spec.name;
        }
    }
    // The search's own defaults are the table's too.
    const SearchParams p;
    EXPECT_EQ(p.n, o.grid);
    EXPECT_EQ(p.depth, o.depth);
    EXPECT_EQ(p.scale, o.initial_scale);
    EXPECT_EQ(p.max_recenters, o.max_recenters);
}

TEST(OptionTable, DefaultsAreWithinTheirRanges) {
    for (const OptionSpec& spec : kOptions) {
        if (spec.type != OptionType::Integer && spec.type != OptionType::Real) continue;
        EXPECT_FALSE(option_range_error(spec, spec.value)) << spec.name;
        EXPECT_LT(spec.lo, spec.hi) << spec.name;
        if (spec.type == OptionType::Integer) {
            EXPECT_LE(spec.hi, std::numeric_limits<int>::max() - 1.0) << spec.name;
        }
    }
}

// Every number is refused just outside its range, and NaN, by optimize itself, naming the option.
TEST(OptionTable, OptimizeRefusesEveryOutOfRangeValue) {
    Mesh mesh = test::jittered_tet_cube(2, 0.1);
    for (const OptionSpec& spec : kOptions) {
        if (spec.type != OptionType::Integer && spec.type != OptionType::Real) continue;
        const double step = spec.type == OptionType::Integer ? 1 : std::max(1e-3 * (spec.hi - spec.lo), 1e-9);
        for (double bad : {spec.lo - step, spec.hi + step, std::numeric_limits<double>::quiet_NaN()}) {
            if (spec.type == OptionType::Integer && std::isnan(bad)) continue;
            OptimizeOptions o;
            o.max_iterations = 1;
            set_value(o, spec, bad);
            try {
                optimize(mesh, o);
                ADD_FAILURE() << spec.name << " = " << bad << " accepted";
            } catch (const OptionError& e) {
                EXPECT_EQ(std::string(e.what()).rfind(std::string(spec.name) + " must be within [", 0), 0u) << e.what();
            }
        }
        for (double good : {spec.lo, spec.hi}) {
            OptimizeOptions o;
            set_value(o, spec, good);
            EXPECT_NO_THROW(check_option_ranges(o)) << spec.name << " = " << good;
        }
    }
}

TEST(OptionTable, NumbersAreSpelledAsByHand) {
    EXPECT_EQ(format_option_value(1e-4), "1e-4");
    EXPECT_EQ(format_option_value(1.5e-3), "1.5e-3");
    EXPECT_EQ(format_option_value(0.15), "0.15");
    EXPECT_EQ(format_option_value(100), "100");
    EXPECT_EQ(format_option_value(0), "0");
    EXPECT_EQ(format_option_value(-2), "-2");
    EXPECT_EQ(format_option_value(1e6), "1e6");
    EXPECT_EQ(format_option_value(1e-15), "1e-15");
}

TEST(OptionTable, HelpCarriesTheDefault) {
    EXPECT_EQ(option_help(option_spec("grid")), "Candidates per axis n (default 8)");
    EXPECT_EQ(option_help(option_spec("depth")), "Grid shrinks per vertex update, n_greedy of Algorithm 1 (default 3: four grid levels)");
    EXPECT_EQ(option_help(option_spec("tolerance")).substr(option_help(option_spec("tolerance")).size() - 14), "(default 1e-4)");
    for (const OptionSpec& spec : kOptions)
        if (spec.type == OptionType::Text && spec.name != "surface") {
            EXPECT_NE(spec.help.find(spec.text), std::string_view::npos) << spec.name << ": help does not name the default";
        }
}

}  // namespace
}  // namespace dmo
