#!/usr/bin/env bash
# Fails when a translation is behind the sources: runs lupdate (the options of
# translations/CMakeLists.txt) into a temporary copy of each .ts and looks for what it marks
# unfinished, vanished or obsolete; then checks that each translation keeps the
# placeholders (%1, %n) of its source. Usage: check_translations.sh SOURCE_DIR
set -euo pipefail
src=$1
lupdate=${LUPDATE:-lupdate}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The folders lupdate scans: UG_LUPDATE_DIRS of translations/CMakeLists.txt, read from there.
read -r -a dirs <<<"$(sed -n 's/^set(UG_LUPDATE_DIRS \(.*\))$/\1/p' "$src/translations/CMakeLists.txt")"
[ "${#dirs[@]}" -gt 0 ] || { echo "no UG_LUPDATE_DIRS in $src/translations/CMakeLists.txt" >&2; exit 1; }
status=0
for ts in "$src"/translations/underglass_*.ts; do
    name=$(basename "$ts")
    cp "$ts" "$tmp/$name"
    # (lupdate warns about every file-local tr() helper; show that only when it fails)
    only=()
    [ "$name" = underglass_en.ts ] && only=(-pluralonly) # English: its plural forms alone
    (cd "$src" && "$lupdate" -silent -locations none -no-ui-lines "${only[@]}" "${dirs[@]}" -ts "$tmp/$name") \
        2>"$tmp/lupdate.log" || { cat "$tmp/lupdate.log" >&2; exit 1; }
    for kind in unfinished vanished obsolete; do
        n=$(grep -c "type=\"$kind\"" "$tmp/$name" || true)
        if [ "$n" -ne 0 ]; then
            echo "$name: $n $kind string(s); run: cmake --build BUILD --target ug_update_translations, then translate" >&2
            grep -B3 "type=\"$kind\"" "$tmp/$name" | grep "<source>" | head -20 >&2
            status=1
        fi
    done
    total=$(grep -c "<message" "$tmp/$name")
    echo "$name: $total strings"
done
if [ -n "${PYTHON:-}" ] && [ -x "${PYTHON:-}" ]; then
    "$PYTHON" - "$src"/translations/underglass_*.ts <<'PY' || status=1
import re, sys
import xml.etree.ElementTree as ET
bad = 0
for path in sys.argv[1:]:
    for ctx in ET.parse(path).getroot().iter("context"):
        for m in ctx.iter("message"):
            src = m.findtext("source") or ""
            t = m.find("translation")
            forms = [f.text or "" for f in t.iter("numerusform")] or [t.text or ""]
            want = sorted(set(re.findall(r"%(?:\d+|n)", src)))
            for f in forms:
                got = sorted(set(re.findall(r"%(?:\d+|n)", f)))
                if got != want or f.count("<b>") != src.count("<b>"):
                    print(f"{path}: {src!r} -> {f!r}: placeholders or markup differ", file=sys.stderr)
                    bad = 1
sys.exit(bad)
PY
fi
exit $status
