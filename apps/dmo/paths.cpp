#include "paths.hpp"

#include <unistd.h>

#include <filesystem>

#include "dmo/error.hpp"

namespace dmo::cli {

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec)) return true;
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

void check_writable_file(const std::string& flag, const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw OptionError(flag + " '" + path + "' is a directory");
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    const std::string dir = parent.empty() ? "." : parent.string();
    if (!std::filesystem::is_directory(dir, ec))
        throw OptionError(flag + " '" + path + "': directory '" + dir + "' does not exist");
    if (access(dir.c_str(), W_OK | X_OK) != 0) throw OptionError(flag + " '" + path + "': directory '" + dir + "' is not writable");
}

}  // namespace dmo::cli
