#pragma once
// OpenMP threads that wait at a barrier spin by default: on a machine where
// another process holds a core, a spinning thread takes the time the thread
// it waits for needs, and a run on 2 threads becomes slower than on one.
// The CLI therefore asks for passive waiting (sleeping at barriers) unless the
// user set OMP_WAIT_POLICY. The OpenMP runtime reads it when it is loaded,
// before main, so the command restarts itself once with it set.
namespace dmo::cli {

/// Restarts the program with OMP_WAIT_POLICY=passive when it is unset;
/// returns (doing nothing) when it is set or the restart fails.
void prefer_passive_waiting(char** argv);

}  // namespace dmo::cli
