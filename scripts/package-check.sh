#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# HydroCast's Debian package, checked: builds the .deb with CPack in a build
# tree, runs lintian on it (fails on any error, prints every tag), checks the
# file list, the control fields and the dependencies with dpkg-deb, and that
# no binary carries an RPATH. As root (or with passwordless sudo) it also
# installs the package with apt-get, runs the installed programs (version,
# an offscreen start and quit of the desktop app) and removes it again.
#   scripts/package-check.sh [BUILD_DIR]      (default: build)
#   HC_PACKAGE_INSTALL=0 scripts/package-check.sh ...   never install, even as root
# Writes BUILD_DIR/package/hydrocast_*.deb and BUILD_DIR/package/lintian.txt.
set -euo pipefail
SRC="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="$(cd "${1:-$SRC/build}" && pwd)"
fail() {
  echo "package-check: FAIL: $*" >&2
  exit 1
}

[ -f "$BUILD/CPackConfig.cmake" ] || fail "$BUILD/CPackConfig.cmake missing: configure the build tree first"
for tool in cpack dpkg-deb lintian readelf; do
  command -v "$tool" >/dev/null || fail "$tool not found (scripts/install-deps.sh installs it)"
done

echo "package-check: building the packaged programs and files in $BUILD"
cmake --build "$BUILD" -j2 --target hc_package_inputs >/dev/null

PKGDIR="$BUILD/package"
rm -rf "$PKGDIR"
(cd "$BUILD" && cpack -G DEB --config "$BUILD/CPackConfig.cmake" >"$BUILD/cpack.log" 2>&1) ||
  { cat "$BUILD/cpack.log" >&2; fail "cpack failed"; }
DEBS=("$PKGDIR"/hydrocast_*.deb)
[ ${#DEBS[@]} -eq 1 ] && [ -f "${DEBS[0]}" ] || fail "expected one hydrocast_*.deb in $PKGDIR"
DEB="${DEBS[0]}"
VERSION="$(dpkg-deb -f "$DEB" Version)"
echo "package-check: $(basename "$DEB"): $(stat -c %s "$DEB") bytes, installed size $(dpkg-deb -f "$DEB" Installed-Size) KiB"

# lintian: every tag printed, errors fail
lintian --pedantic --display-info "$DEB" >"$PKGDIR/lintian.txt" 2>&1 || true
grep -v '^N:' "$PKGDIR/lintian.txt" | sed 's/^/  lintian: /' || true
if grep -q '^E:' "$PKGDIR/lintian.txt"; then fail "lintian reports errors (above)"; fi
echo "package-check: lintian: $(grep -c '^E:' "$PKGDIR/lintian.txt" || true) errors," \
  "$(grep -c '^W:' "$PKGDIR/lintian.txt" || true) warnings, $(grep -c '^[IP]:' "$PKGDIR/lintian.txt" || true) info/pedantic"

# control fields
[ "$(dpkg-deb -f "$DEB" Package)" = hydrocast ] || fail "package name is not hydrocast"
[ "$(dpkg-deb -f "$DEB" Section)" = science ] || fail "section is not science"
[ -n "$(dpkg-deb -f "$DEB" Maintainer)" ] || fail "no maintainer"
[ -n "$(dpkg-deb -f "$DEB" Description)" ] || fail "no description"
DEPENDS="$(dpkg-deb -f "$DEB" Depends)"
echo "package-check: Depends: $DEPENDS"
for d in libqt6core6 libqt6gui6 libqt6widgets6 libqt6serialport6 libqt6svg6 qt6-qpa-plugins \
  libsqlite3-0 libc6 libstdc++6; do
  echo "$DEPENDS" | tr ',' '\n' | awk '{print $1}' | grep -qxF "$d" || fail "Depends lacks $d"
done

# the file list
LIST="$(dpkg-deb -c "$DEB")"
for f in usr/bin/hydrocast usr/bin/hydrocast-cli usr/bin/hydrocast-rig \
  usr/share/applications/hydrocast.desktop \
  usr/share/icons/hicolor/scalable/apps/hydrocast.svg \
  usr/share/icons/hicolor/256x256/apps/hydrocast.png \
  usr/share/hydrocast/rigs/paper.json usr/share/hydrocast/rigs/worn-seal.json \
  usr/share/hydrocast/protocols/paper.json \
  usr/share/doc/hydrocast/copyright usr/share/doc/hydrocast/changelog.gz usr/share/doc/hydrocast/README.md \
  usr/share/man/man1/hydrocast.1.gz usr/share/man/man1/hydrocast-cli.1.gz usr/share/man/man1/hydrocast-rig.1.gz; do
  echo "$LIST" | grep -Eq " \./$f\$" || fail "$f is not in the package"
done
if echo "$LIST" | awk '{print $2}' | grep -qv '^root/root$'; then fail "files not owned by root/root"; fi
if echo "$LIST" | grep -Eq ' \./(usr/local|home|root|tmp|work)/'; then fail "files outside /usr"; fi

# the unpacked contents: no RPATH, the PNG is 256 x 256 px, the changelog names this version
X="$(mktemp -d)"
trap 'rm -rf "$X"' EXIT
dpkg-deb -x "$DEB" "$X"
for b in "$X"/usr/bin/*; do
  if readelf -d "$b" | grep -Eq 'RPATH|RUNPATH'; then fail "$(basename "$b") has an RPATH: $(readelf -d "$b" | grep -E 'RPATH|RUNPATH')"; fi
done
png_dims="$(od -An -tu1 -j16 -N8 "$X/usr/share/icons/hicolor/256x256/apps/hydrocast.png" | tr -s ' ')"
[ "$png_dims" = " 0 0 1 0 0 0 1 0" ] || fail "the hicolor 256x256 icon is not 256 x 256 px (IHDR bytes:$png_dims)"
zcat "$X/usr/share/doc/hydrocast/changelog.gz" | head -1 | grep -q "^hydrocast ($VERSION)" ||
  fail "changelog.gz does not start with version $VERSION"
if command -v desktop-file-validate >/dev/null; then
  desktop-file-validate "$X/usr/share/applications/hydrocast.desktop" || fail "desktop-file-validate"
fi
echo "package-check: contents, control fields and dependencies OK"

# install, run, remove (root or passwordless sudo only)
if [ "${HC_PACKAGE_INSTALL:-1}" = 0 ]; then
  echo "package-check: HC_PACKAGE_INSTALL=0: install, run and remove skipped"
  exit 0
fi
SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    SUDO=(sudo -n)
  else
    echo "package-check: not root and no passwordless sudo: install, run and remove skipped"
    exit 0
  fi
fi
APT=("${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300 -y -q)
was_installed=0
dpkg-query -W -f='${Status}' hydrocast 2>/dev/null | grep -q "install ok installed" && was_installed=1
(cd "$PKGDIR" && "${APT[@]}" install --reinstall "./$(basename "$DEB")") >"$PKGDIR/apt-install.log" 2>&1 ||
  { cat "$PKGDIR/apt-install.log" >&2; fail "apt-get install ./$(basename "$DEB")"; }
echo "package-check: installed with apt-get"
status=0
out="$(/usr/bin/hydrocast --version)" || status=1
[ "$out" = "hydrocast $VERSION" ] || { echo "installed hydrocast --version: '$out'" >&2; status=1; }
/usr/bin/hydrocast-cli --help >/dev/null 2>&1 || { echo "installed hydrocast-cli --help failed" >&2; status=1; }
/usr/bin/hydrocast-rig --help >/dev/null 2>&1 || { echo "installed hydrocast-rig --help failed" >&2; status=1; }
H="$X/home"
mkdir -p "$H"
shown="$(HOME="$H" XDG_CONFIG_HOME="$H/.config" QT_QPA_PLATFORM=offscreen QT_LOGGING_RULES='qt.qpa.*=false' \
  timeout 60 /usr/bin/hydrocast --quit-after-show 2>&1)" || { echo "$shown" >&2; status=1; }
echo "$shown" | grep -Eq 'shown in [0-9]+ ms' || { echo "offscreen start: '$shown'" >&2; status=1; }
echo "package-check: installed /usr/bin/hydrocast --version: $out; offscreen start: $(echo "$shown" | grep -Eo 'shown in [0-9]+ ms' || true)"
if [ "$was_installed" -eq 0 ]; then
  "${APT[@]}" purge hydrocast >"$PKGDIR/apt-remove.log" 2>&1 || { cat "$PKGDIR/apt-remove.log" >&2; fail "apt-get purge hydrocast"; }
  [ ! -e /usr/bin/hydrocast ] || fail "/usr/bin/hydrocast still there after purge"
  echo "package-check: removed again"
fi
[ "$status" -eq 0 ] || fail "the installed programs did not run (above)"
echo "package-check: OK"
