#pragma once
#include <string>

namespace dmo::cli {

/// With mimalloc: restarts the tool (same arguments) with mimalloc's large OS
/// pages enabled, unless MIMALLOC_LARGE_OS_PAGES is already set; returns when
/// nothing is to be done or the restart fails. Call before reading the input.
void use_large_pages(char** argv);

/// The allocator the tool runs with (for the report): "mimalloc (large OS pages)", "mimalloc" or "system malloc".
std::string allocator_name();

}  // namespace dmo::cli
