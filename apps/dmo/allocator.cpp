// The tool's memory allocator. With mimalloc linked in (DMO_HAVE_MIMALLOC),
// it replaces malloc for the whole process and backs its memory with 2 MiB
// pages: the optimizer allocates its per-vertex and per-element arrays once,
// and touching them 4 KiB page by page costs more than the set-up work itself
// on small meshes (one page fault each; on virtual machines each is a trap);
// on big meshes the sweeps also miss the TLB less (875k vertices: 4.2 instead
// of 5.6 us per vertex update, the whole command 3x faster). The price is
// peak memory: whole 2 MiB pages, committed early (+25 % at 276k tets, +7 %
// at 5.3M). Results do not depend on the allocator.
#include "allocator.hpp"

#include <cstdlib>

#include <unistd.h>

#ifdef DMO_HAVE_MIMALLOC
#include <mimalloc.h>
#endif

namespace dmo::cli {

void restart_with_runtime_settings(char** argv) {
    bool changed = false;
    const auto prefer = [&](const char* name, const char* value) {
        if (std::getenv(name) == nullptr && setenv(name, value, 0) == 0) changed = true;
    };
    // OpenMP threads that wait at a barrier spin by default: where another
    // process holds a core, a spinning thread takes the time the thread it
    // waits for needs, and 2 threads run slower than one. Sleeping costs
    // microseconds per barrier, and sweeps with little work per colour run on
    // one thread anyway.
    prefer("OMP_WAIT_POLICY", "passive");
#ifdef DMO_HAVE_MIMALLOC
    // A user's own MIMALLOC_LARGE_OS_PAGES (0 turns it off) is kept.
    prefer("MIMALLOC_LARGE_OS_PAGES", "1");
#endif
    if (!changed) return;
    // The executable's own path (not argv[0], which need not name a file).
    char path[4096];
    const ssize_t length = readlink("/proc/self/exe", path, sizeof path - 1);
    if (length <= 0) return;
    path[length] = '\0';
    execv(path, argv);  // returns only on failure: go on as we are (the settings then change nothing)
}

std::string allocator_name() {
#ifdef DMO_HAVE_MIMALLOC
    return mi_option_is_enabled(mi_option_large_os_pages) ? "mimalloc (large OS pages)" : "mimalloc";
#else
    return "system malloc";
#endif
}

}  // namespace dmo::cli
