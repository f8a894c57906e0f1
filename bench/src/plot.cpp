// PNG plots through gnuplot (see plot.h).
#include "plot.h"

#include <cstdlib>
#include <fstream>
#include <iostream>

#include <unistd.h>

namespace bench {
namespace {

bool haveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool installGnuplot() {
    std::cerr << "fluid-bench: gnuplot is missing; installing Debian's gnuplot-nox for the plots\n";
    const char* command = geteuid() == 0
                              ? "DEBIAN_FRONTEND=noninteractive apt-get install -y -q gnuplot-nox >/dev/null 2>&1 || "
                                "(apt-get update -q >/dev/null 2>&1 && DEBIAN_FRONTEND=noninteractive apt-get "
                                "install -y -q gnuplot-nox >/dev/null 2>&1)"
                              : "sudo -n env DEBIAN_FRONTEND=noninteractive apt-get install -y -q gnuplot-nox "
                                ">/dev/null 2>&1";
    return std::system(command) == 0 && haveGnuplot();
}

}  // namespace

bool runGnuplot(const std::string& script, const std::string& scriptPath) {
    {
        std::ofstream out(scriptPath);
        if (!out || !(out << script)) {
            std::cerr << "fluid-bench: cannot write " << scriptPath << "\n";
            return false;
        }
    }
    if (!haveGnuplot() && !installGnuplot()) {
        std::cerr << "fluid-bench: no gnuplot (apt-get install gnuplot-nox); plot skipped, script in " << scriptPath
                  << "\n";
        return false;
    }
    const std::string command = "gnuplot '" + scriptPath + "'";
    if (std::system(command.c_str()) != 0) {
        std::cerr << "fluid-bench: gnuplot failed on " << scriptPath << "\n";
        return false;
    }
    return true;
}

}  // namespace bench
