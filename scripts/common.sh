# Shared by scripts/run.sh and scripts/test.sh: install what is missing, configure, build.
# Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail
UG_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
UG_BUILD=${UG_BUILD:-$UG_ROOT/build}

say() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }

ug_install_packages() {
    local missing=()
    while read -r pkg; do
        [[ -z "$pkg" || "$pkg" == \#* ]] && continue
        dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
    done < "$UG_ROOT/scripts/packages.txt"
    if [ ${#missing[@]} -eq 0 ]; then
        say "all Debian packages are installed"
        return
    fi
    say "installing ${#missing[@]} Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -ne 0 ] && sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

ug_build() {
    local werror=${UG_WERROR:-OFF}
    if [ ! -f "$UG_BUILD/build.ninja" ] || [ "$(grep -c "UG_WERROR:BOOL=$werror" "$UG_BUILD/CMakeCache.txt" 2>/dev/null)" = 0 ]; then
        say "configuring a Release build in $UG_BUILD"
        cmake -S "$UG_ROOT" -B "$UG_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DUG_WERROR="$werror"
    fi
    say "building (incremental)"
    cmake --build "$UG_BUILD" -j "$(nproc)"
}
