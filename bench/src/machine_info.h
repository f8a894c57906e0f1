// The machine and build a benchmark ran on, recorded at the top of every CSV file it writes.
#pragma once

#include <string>

namespace bench {

struct MachineInfo {
    std::string cpu;        ///< model name from /proc/cpuinfo ("unknown" elsewhere)
    int cores = 0;          ///< hardware threads (std::thread::hardware_concurrency)
    std::string compiler;   ///< compiler and version
    std::string buildType;  ///< CMake build type the benchmark was built with
    std::string flags;      ///< instruction set: "x86-64 (default)" or "native"
};

MachineInfo machineInfo();

/// One line: "cpu, N cores, compiler, build type, flags".
std::string describe(const MachineInfo& m);

}  // namespace bench
