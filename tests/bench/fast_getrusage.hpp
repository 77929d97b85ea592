#pragma once
// A process-wide getrusage override, linked only into bench_core_nmpc (fast_getrusage.cpp), to
// measure what Ipopt 3.11's internal timers cost an NMPC solve. The tactics process does not
// use it: the measured gain is ~3 % of a 1.1 ms solve (warm starts need one Ipopt iteration),
// not worth changing a libc function for a whole process.
//
// Why: Debian's Ipopt 3.11 times each internal task with getrusage (≈ 3,400 system calls per
// NMPC solve here, shared/reference/IPOPT.md) and, unlike newer Ipopt, cannot switch that off.
// While enabled, getrusage(RUSAGE_SELF) in this process answers from the vDSO's monotonic clock
// (no system call): ru_utime is the monotonic time, every other field 0. So Ipopt's
// max_cpu_time becomes a wall-clock cap, the stricter one for a 20 ms cycle. Other callers
// (RUSAGE_CHILDREN, RUSAGE_THREAD) and the disabled state go to the kernel unchanged.

namespace omni::bench {

/// Switches the override on or off (off at process start).
void enableFastGetrusage(bool enabled);
bool fastGetrusageEnabled();

}  // namespace omni::bench
