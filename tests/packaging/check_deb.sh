#!/usr/bin/env bash
# The DEB as a workstation gets it: build it with CPack, lintian (no errors), install it
# with dpkg (apt-get -f install for what it depends on), run the installed CLI on the
# installed demo session, validate the desktop entry and the AppStream metainfo, remove it.
# The package is removed whatever happens. Skipped (77) unless root with dpkg, or when an
# underglass package is installed already (the test would replace it).
# Usage: check_deb.sh BUILD_DIR VERSION
set -euo pipefail
build=$1
version=$2
say() { echo "-- $*"; }
skip() { echo "SKIP: $*"; exit 77; }

[ "$(id -u)" -eq 0 ] || skip "needs root (dpkg -i)"
command -v dpkg >/dev/null && command -v cpack >/dev/null || skip "needs dpkg and cpack"
for tool in lintian desktop-file-validate appstreamcli; do
    command -v $tool >/dev/null || { echo "FAIL: $tool is missing (scripts/packages.txt)"; exit 1; }
done

# One run at a time on this machine (several build trees may share it).
exec 9>/tmp/underglass-deb-test.lock
flock -w 240 9 || { echo "FAIL: another DEB test holds /tmp/underglass-deb-test.lock"; exit 1; }
if dpkg-query -W -f='${Status}' underglass 2>/dev/null | grep -q "install ok installed"; then
    skip "an underglass package is installed already; not replacing it"
fi

tmp=$(mktemp -d)
installed=0
cleanup() {
    local rc=$?
    if [ $installed -eq 1 ]; then
        say "removing the package"
        dpkg -r underglass >/dev/null || rc=1
        if [ -e /usr/bin/underglass-cli ] || [ -d /usr/share/underglass ]; then
            echo "FAIL: files left after dpkg -r"; rc=1
        fi
    fi
    rm -rf "$tmp"
    exit $rc
}
trap cleanup EXIT
trap 'exit 1' INT TERM

say "cpack -G DEB"
(cd "$build" && cpack -G DEB -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; exit 1; }
deb=$(ls "$tmp"/pkg/underglass_"$version"_*.deb)
say "built $(basename "$deb")"
dpkg-deb -f "$deb"

say "lintian"
lintian --fail-on error "$deb" || { echo "FAIL: lintian reports errors"; exit 1; }

say "dpkg -i"
installed=1
if ! dpkg -i "$deb"; then
    DEBIAN_FRONTEND=noninteractive apt-get -f install -y -o DPkg::Lock::Timeout=120
fi
dpkg-query -W -f='${Status}\n' underglass | grep -q "install ok installed"

say "installed files"
for f in /usr/bin/underglass /usr/bin/underglass-cli \
         /usr/share/underglass/demo/demo.ugsession /usr/share/underglass/ocio/config.ocio \
         /usr/share/underglass/pigments/curtis.json \
         /usr/share/underglass/translations/underglass_nl.qm /usr/share/underglass/translations/underglass_fr.qm \
         /usr/share/applications/org.underglass.Underglass.desktop \
         /usr/share/metainfo/org.underglass.Underglass.metainfo.xml \
         /usr/share/mime/packages/underglass.xml \
         /usr/share/icons/hicolor/scalable/apps/org.underglass.Underglass.svg \
         /usr/share/man/man1/underglass-cli.1.gz /usr/share/doc/underglass/copyright; do
    [ -e "$f" ] || { echo "FAIL: $f is not installed"; exit 1; }
done
for size in 16 22 24 32 48 64 128 256 512; do
    [ -e /usr/share/icons/hicolor/${size}x${size}/apps/org.underglass.Underglass.png ] ||
        { echo "FAIL: no ${size}x${size} icon"; exit 1; }
done
[ -e /usr/share/mime/application/x-underglass-project.xml ] ||
    { echo "FAIL: the MIME database does not know application/x-underglass-project"; exit 1; }

say "desktop-file-validate, appstreamcli validate"
desktop-file-validate /usr/share/applications/org.underglass.Underglass.desktop
appstreamcli validate --no-net /usr/share/metainfo/org.underglass.Underglass.metainfo.xml

say "the installed CLI"
out=$(/usr/bin/underglass-cli --version)
[ "$out" = "underglass-cli $version" ] || { echo "FAIL: --version printed '$out'"; exit 1; }
LANGUAGE=nl LANG=nl_NL.UTF-8 /usr/bin/underglass-cli --help | grep -q "Opdrachten:" ||
    { echo "FAIL: the installed CLI does not speak Dutch"; exit 1; }
LANGUAGE=fr LANG=fr_FR.UTF-8 /usr/bin/underglass-cli --help | grep -q "Commandes" ||
    { echo "FAIL: the installed CLI does not speak French"; exit 1; }
QT_QPA_PLATFORM=offscreen /usr/bin/underglass --version | grep -q "$version"

say "the demo, from the installed files"
mkdir -p "$tmp/work"
cd "$tmp/work"
# A bare name: the CLI finds it in /usr/share/underglass/demo/.
LANG=C.UTF-8 /usr/bin/underglass-cli replay demo.ugsession --out demo.ugproj
LANG=C.UTF-8 /usr/bin/underglass-cli validate demo.ugproj
LANG=C.UTF-8 /usr/bin/underglass-cli export demo.ugproj --format exr --out frames/demo_####.exr
n=$(ls frames/demo_*.exr | wc -l)
[ "$n" -gt 0 ] || { echo "FAIL: the demo export wrote no frames"; exit 1; }
say "exported $n EXR frames"
cd /
say "ok"
