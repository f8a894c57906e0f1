# Installs the Debian packages the build needs, only when some are missing. Sourced by demo.sh and test.sh.
# apt-get runs as root directly, otherwise through sudo; nothing is installed when everything is there.

FLUID_DEBIAN_PACKAGES=(cmake g++ make pkg-config catch2 libstb-dev libbox2d-dev libbenchmark-dev
                       libsdl2-dev xvfb xauth)  # the viewer and its screenshot test under Xvfb

fluid_install_deps() {
    local missing=() package
    for package in "${FLUID_DEBIAN_PACKAGES[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$package")
        fi
    done
    if [ "${#missing[@]}" -eq 0 ]; then
        return 0
    fi
    echo "install_deps: installing missing Debian packages: ${missing[*]}" >&2
    local as_root=()
    if [ "$(id -u)" -ne 0 ]; then
        if ! command -v sudo >/dev/null 2>&1; then
            echo "install_deps: not root and no sudo; install these packages first: ${missing[*]}" >&2
            return 1
        fi
        as_root=(sudo)
    fi
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}
