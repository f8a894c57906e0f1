// The machine and build a benchmark ran on (see machine_info.h).
#include "machine_info.h"

#include <fstream>
#include <thread>

#ifndef FLUID_BENCH_BUILD_TYPE
#define FLUID_BENCH_BUILD_TYPE "unknown"
#endif

namespace bench {

MachineInfo machineInfo() {
    MachineInfo m;
    m.cpu = "unknown";
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);) {
        if (line.rfind("model name", 0) != 0) continue;
        const std::size_t colon = line.find(':');
        if (colon != std::string::npos) m.cpu = line.substr(line.find_first_not_of(' ', colon + 1));
        break;
    }
    m.cores = static_cast<int>(std::thread::hardware_concurrency());
#if defined(__clang__)
    m.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
    m.compiler = "g++ " __VERSION__;
#else
    m.compiler = "unknown";
#endif
    m.buildType = FLUID_BENCH_BUILD_TYPE;
#ifdef FLUID_BENCH_NATIVE
    m.flags = "native (-march=native)";
#else
    m.flags = "x86-64 (default)";
#endif
    return m;
}

std::string describe(const MachineInfo& m) {
    return m.cpu + ", " + std::to_string(m.cores) + " cores, " + m.compiler + ", " + m.buildType + ", " + m.flags;
}

}  // namespace bench
