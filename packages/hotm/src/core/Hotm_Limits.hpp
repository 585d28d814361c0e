#pragma once
// Counts from the input that drive allocations (hatches, probes, ...) are checked before anything is allocated:
// against a plausible bound for what they count, and against the memory this machine has, so that a typo in an
// exponent is an input error at once, not a minute of allocation ending in std::bad_alloc.
#include <string>

namespace hotm {

// Bytes of memory available to a new allocation (MemAvailable of /proc/meminfo; the physical memory if absent).
double availableMemoryBytes();

// "" if count entries of bytesEach bytes are plausible, else the problem: "'<parameter>' = N ... (at most
// plausible <what>; this machine has X GB available)". Callers throw it as their kind of input error.
std::string allocationProblem(const std::string& parameter, double count, double plausible, double bytesEach,
                              const std::string& what);

}  // namespace hotm
