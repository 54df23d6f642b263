#pragma once
// "Did you mean" hints for mistyped options and subcommands.
#include <CLI/CLI.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace dmo::cli {

/// Edit distance counting an adjacent transposition as one edit ("gird" -> "grid": 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `word`, or "" when none is near enough to be a typo of it.
std::string nearest(std::string_view word, const std::vector<std::string>& candidates);

/// The message for a failed parse: CLI11's, with the nearest option of the
/// selected subcommand for each unexpected option ("did you mean --grid for
/// --gird?"), or, for an unknown subcommand, the nearest one.
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv);

}  // namespace dmo::cli
