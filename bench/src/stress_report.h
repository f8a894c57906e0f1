// Tables, CSV and plot of the stress matrix (see stress.h).
#pragma once

#include <string>
#include <vector>

#include "machine_info.h"
#include "stress.h"

namespace bench {

/// Prints the matrix on stdout, writes <out>/stress.csv and <out>/stress.png; with check, prints a line
/// starting FAIL for every failing cell. Returns the number of failing cells.
int reportStress(const std::vector<StressCell>& cells, const std::string& out, const MachineInfo& machine,
                 bool check);

}  // namespace bench
