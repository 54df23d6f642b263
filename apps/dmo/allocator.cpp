// The tool's memory allocator. With mimalloc linked in (DMO_HAVE_MIMALLOC),
// it replaces malloc for the whole process, and for small inputs it backs its
// memory with 2 MiB pages: the optimizer allocates its per-vertex and
// per-element arrays once, and touching them 4 KiB page by page costs more
// than the set-up work itself on small meshes (one page fault each; on virtual
// machines each is a trap). Large pages also raise the peak memory (whole 2 MiB
// pages, committed early: +25 % on a 276k-tet mesh), so big inputs keep 4 KiB
// pages, where faults are a small share of the work. Results do not depend on
// the allocator.
#include "allocator.hpp"

#include <cstdlib>
#include <system_error>

#ifdef DMO_HAVE_MIMALLOC
#include <mimalloc.h>
#include <unistd.h>
#endif

namespace dmo::cli {

void use_large_pages(char** argv, const std::filesystem::path& input) {
#ifdef DMO_HAVE_MIMALLOC
    // mimalloc takes its large-page option from the environment when the
    // process starts, before main; so the tool restarts itself once with the
    // option set. A user's own MIMALLOC_LARGE_OS_PAGES (0 turns it off) is kept.
    if (std::getenv("MIMALLOC_LARGE_OS_PAGES") != nullptr) return;
    std::error_code error;
    const auto bytes = std::filesystem::file_size(input, error);
    if (error || bytes > kLargePagesUpTo) return;
    if (setenv("MIMALLOC_LARGE_OS_PAGES", "1", 0) != 0) return;
    execv("/proc/self/exe", argv);  // returns only on failure: go on as we are
#else
    (void)argv;
    (void)input;
#endif
}

std::string allocator_name() {
#ifdef DMO_HAVE_MIMALLOC
    return mi_option_is_enabled(mi_option_large_os_pages) ? "mimalloc (large OS pages)" : "mimalloc";
#else
    return "system malloc";
#endif
}

}  // namespace dmo::cli
