#pragma once
// Checks of the files the CLI writes besides the mesh (report, plots), made
// before the work so that a wrong path costs no optimisation.
#include <string>

namespace dmo::cli {

/// The two paths name the same file (or would, once created).
bool same_file(const std::string& a, const std::string& b);

/// `path` (given with option `flag`) can be created or replaced: it is not a
/// directory and its directory exists and is writable. Throws OptionError
/// naming the option and the path.
void check_writable_file(const std::string& flag, const std::string& path);

}  // namespace dmo::cli
