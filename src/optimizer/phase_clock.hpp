#pragma once
// Times the optimizer's set-up phase by phase (OptimizeReport::setup_phases).
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace dmo {

class PhaseClock {
public:
    explicit PhaseClock(std::vector<std::pair<std::string, double>>& phases) : phases_(phases) {}
    /// Records the time since the previous lap (or the clock's start) under `name`.
    void lap(const char* name) {
        const auto now = std::chrono::steady_clock::now();
        phases_.emplace_back(name, std::chrono::duration<double>(now - last_).count());
        last_ = now;
    }

private:
    std::vector<std::pair<std::string, double>>& phases_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace dmo
