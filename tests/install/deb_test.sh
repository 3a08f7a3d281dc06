#!/usr/bin/env bash
# The Debian package CPack makes: its Depends (dpkg-shlibdeps' run-time
# libraries and the hand-listed ones), its files, and, unpacked into a
# temporary root, used as a new user would (use_prefix.sh).
#   deb_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" source="$2"
work=$(mktemp -d "${TMPDIR:-/tmp}/parkstack_deb_XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "deb_test: $*" >&2; exit 1; }

(cd "$work" && cpack --config "$build/CPackConfig.cmake" -B "$work/package" > "$work/cpack.log" 2>&1) \
  || { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/package/parkstack_*_amd64.deb)
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for want in libompl16 libbox2d2 libosmesa6 libegl1 libpng16-16 libfreetype6 libstdc++6 libeigen3-dev ffmpeg \
            fonts-dejavu-core python3-matplotlib python3-numpy; do
  [[ ", $depends," == *", $want "* || ", $depends," == *", $want,"* ]] || fail "Depends lacks $want"
done
dpkg-deb -c "$deb" | awk '{print $6}' > "$work/files"
for want in ./usr/bin/parkstack ./usr/lib/cmake/parkstack/parkstackConfig.cmake ./usr/include/parkstack/stack/run.hpp \
            ./usr/share/parkstack/scenarios/paper/parallel_no_obstacle.json ./usr/share/parkstack/report.py \
            ./usr/lib/python3/dist-packages/parkstack/__init__.py; do
  grep -qxF "$want" "$work/files" || fail "the package lacks $want"
done
grep -q '^./usr/lib/libparkstack_stack.so' "$work/files" || fail "the package lacks libparkstack_stack.so"
! grep -E '^./usr/include/' "$work/files" | grep -vE '^./usr/include/(parkstack/.*)?$' || fail "headers outside usr/include/parkstack"

dpkg-deb -x "$deb" "$work/root"
"$work/root/usr/bin/parkstack" --version
"$(dirname "$0")/use_prefix.sh" "$work/root/usr" "$source" "$work" --same-headers-checked
echo "deb_test: passed"
