#pragma once
#include <cstdint>
#include <filesystem>
#include <string>

namespace dmo::cli {

/// Inputs up to this size get large pages (about 30k vertices in text formats).
inline constexpr std::uintmax_t kLargePagesUpTo = std::uintmax_t{8} << 20;

/// With mimalloc and an input file of at most kLargePagesUpTo bytes: restarts
/// the tool (same arguments) with mimalloc's large OS pages enabled, unless
/// MIMALLOC_LARGE_OS_PAGES is already set; returns when nothing is to be done
/// or the restart fails. Call before reading the input.
void use_large_pages(char** argv, const std::filesystem::path& input);

/// The allocator the tool runs with (for the report): "mimalloc (large OS pages)", "mimalloc" or "system malloc".
std::string allocator_name();

}  // namespace dmo::cli
