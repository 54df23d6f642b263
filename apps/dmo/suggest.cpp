#include "suggest.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>

namespace dmo::cli {

std::size_t edit_distance(std::string_view a, std::string_view b) {
    // Optimal string alignment: three rows of the Levenshtein table.
    std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
    std::iota(previous.begin(), previous.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                current[j] = std::min(current[j], before[j - 2] + 1);
        }
        std::swap(before, previous);
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::string nearest(std::string_view word, const std::vector<std::string>& candidates) {
    // A typo changes a few characters: one in short words, up to a quarter in long ones
    // (leading dashes not counted: "--bogus" is not "--focus").
    const std::size_t length = word.size() - std::min(word.find_first_not_of('-'), word.size());
    const std::size_t limit = std::max<std::size_t>(1, length / 4);
    std::string best;
    std::size_t best_distance = limit + 1;
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_distance) best = c, best_distance = d;
    }
    return best;
}

namespace {

std::vector<std::string> option_names(const CLI::App& cmd) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : cmd.get_options())
        for (const std::string& name : opt->get_lnames()) names.push_back("--" + name);
    return names;
}

bool is_number(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
}

}  // namespace

std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
    CLI::App& root = const_cast<CLI::App&>(app);  // CLI11's getters are not const
    const std::vector<CLI::App*> selected = root.get_subcommands();
    if (selected.empty()) {
        std::vector<std::string> commands;
        for (const CLI::App* sub : root.get_subcommands([](CLI::App*) { return true; })) commands.push_back(sub->get_name());
        std::string list;
        for (const std::string& c : commands) list += (list.empty() ? "" : ", ") + c;
        for (int i = 1; i < argc; ++i) {  // the first word, which is not a subcommand
            const std::string word = argv[i];
            if (word.empty() || word[0] == '-') continue;
            const std::string near = nearest(word, commands);
            return "unknown subcommand '" + word + "' (" + (near.empty() ? "subcommands: " + list : "did you mean '" + near + "'?") + ")";
        }
        return std::string(error.what()) + " (subcommands: " + list + ")";
    }
    const CLI::App& cmd = *selected.front();
    const std::vector<std::string> names = option_names(cmd);
    std::vector<std::string> unexpected = cmd.remaining();
    for (const std::string& arg : root.remaining()) unexpected.push_back(arg);
    std::string hints;
    for (const std::string& arg : unexpected) {
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0 || is_number(arg)) continue;
        const std::string word = arg.substr(0, arg.find('='));
        const std::string near = nearest(word, names);
        if (!near.empty() && near != word && hints.find(" for " + word) == std::string::npos)
            hints += (hints.empty() ? "" : ", ") + near + " for " + word;
    }
    return std::string(error.what()) + (hints.empty() ? "" : " (did you mean " + hints + "?)");
}

}  // namespace dmo::cli
