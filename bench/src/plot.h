// PNG plots through gnuplot (Debian's gnuplot-nox), installed with apt-get on first use when missing.
#pragma once

#include <string>

namespace bench {

/// Runs the gnuplot script (which sets its own output file). Installs gnuplot when it is missing (as
/// root, or through sudo without a password); returns false with a message on stderr when it cannot,
/// so a benchmark still writes its CSV without the picture.
bool runGnuplot(const std::string& script, const std::string& scriptPath);

}  // namespace bench
