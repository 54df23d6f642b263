#include "wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>

namespace dmo::cli {

void prefer_passive_waiting(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
    if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
    execv("/proc/self/exe", argv);  // returns only on failure: go on with the policy already loaded
}

}  // namespace dmo::cli
