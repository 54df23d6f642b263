// Texts and range checks generated from the option table.
#include <charconv>
#include <cmath>
#include <system_error>

#include "dmo/error.hpp"
#include "dmo/option_fields.hpp"

namespace dmo {

std::string format_option_value(double value) {
    char buf[64];
    const double mag = std::abs(value);
    if (value == 0 || !std::isfinite(value) || (mag >= 1e-2 && mag < 1e5)) {
        const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
        return ec == std::errc{} ? std::string(buf, end) : std::string("?");
    }
    // Scientific, with the exponent as written by hand: 1.5e-3, 1e6.
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific);
    if (ec != std::errc{}) return "?";
    std::string s(buf, end);
    const std::size_t e = s.find('e');
    std::string exponent = s.substr(e + 1);
    const bool negative = exponent[0] == '-';
    exponent.erase(0, exponent.find_first_not_of("+-0"));
    return s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

std::string option_help(const OptionSpec& spec) {
    switch (spec.type) {
        case OptionType::Text: return std::string(spec.help);
        case OptionType::Flag: return std::string(spec.help) + (spec.value != 0 ? " (default true)" : " (default false)");
        case OptionType::Integer:
        case OptionType::Real: break;
    }
    return std::string(spec.help) + " (default " + format_option_value(spec.value) + std::string(spec.default_note) + ")";
}

std::optional<std::string> option_range_error(const OptionSpec& spec, double value) {
    if (value >= spec.lo && value <= spec.hi) return std::nullopt;  // NaN fails
    return "must be within [" + format_option_value(spec.lo) + ", " + format_option_value(spec.hi) + "] (got " +
           format_option_value(value) + ")";
}

double option_value(const OptimizeOptions& o, const OptionSpec& spec) {
    const OptionMember* member = option_member(spec);
    if (!member) throw OptionError("option " + std::string(spec.name) + " is not a number");
    return std::visit([&](auto m) { return static_cast<double>(o.*m); }, *member);
}

std::string option_text(const OptimizeOptions& o, const OptionSpec& spec) {
    if (spec.name == "metric") return o.user_metric ? "user" : metric_name(o.metric);
    if (spec.name == "boundary") return o.boundary == BoundaryMode::Slide ? "slide" : "fixed";
    if (spec.name == "surface") return o.surface ? o.surface->description : "estimated";
    throw OptionError("option " + std::string(spec.name) + " is not a text option");
}

void check_option_ranges(const OptimizeOptions& o) {
    for (const OptionSpec& spec : kOptions) {
        if (spec.type != OptionType::Integer && spec.type != OptionType::Real) continue;
        if (const auto error = option_range_error(spec, option_value(o, spec)))
            throw OptionError(std::string(spec.name) + " " + *error);
    }
}

}  // namespace dmo
