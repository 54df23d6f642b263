#pragma once
#include <string>

namespace dmo::cli {

/// Restarts the tool once (same arguments) with the runtime settings it wants,
/// each unless the user set it: mimalloc's large OS pages
/// (MIMALLOC_LARGE_OS_PAGES=1, with mimalloc) and passive OpenMP waiting
/// (OMP_WAIT_POLICY=passive). Both runtimes read them when the process starts,
/// before main, hence the restart. Returns when nothing is to be done or the
/// restart fails. Call before reading the input.
void restart_with_runtime_settings(char** argv);

/// The allocator the tool runs with (for the report): "mimalloc (large OS pages)", "mimalloc" or "system malloc".
std::string allocator_name();

}  // namespace dmo::cli
