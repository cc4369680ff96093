#!/usr/bin/env bash
# Make a SWI-Prolog >= 9.1.12 (needed by janus-swi) available and print the directory of its
# `swipl` binary on the last line of stdout.
#
# Order of preference: a new-enough swipl on PATH, a previous build in the cache, the apt package
# when the distribution ships a new-enough one (Debian 13), otherwise a build from Debian's own
# source package of the newer release (Debian 12). The build is cached outside the clone so that a
# fresh clone (CI) reuses it.
set -euo pipefail

MIN_VERSION="9.1.12"
CACHE="${PYRELRL_CACHE:-$HOME/.cache/pyrelrl}"
PREFIX="$CACHE/swipl"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

log() { echo "[setup-swipl] $*" >&2; }

version_ok() {  # version_ok BIN -> 0 if BIN reports a version >= MIN_VERSION
  local v
  v=$("$1" --dump-runtime-variables 2>/dev/null | sed -n 's/^PLVERSION="\([0-9]*\)";/\1/p')
  [ -n "$v" ] || return 1
  local want
  want=$(echo "$MIN_VERSION" | awk -F. '{printf "%d", $1*10000+$2*100+$3}')
  [ "$v" -ge "$want" ]
}

apt_updated=0
apt_install() {
  if [ $apt_updated -eq 0 ]; then
    log "apt-get update"
    $SUDO apt-get update -qq >&2
    apt_updated=1
  fi
  log "apt-get install $*"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "$@" >&2
}

if command -v swipl >/dev/null 2>&1 && version_ok "$(command -v swipl)"; then
  log "using $(command -v swipl)"
  dirname "$(command -v swipl)"
  exit 0
fi
if [ -x "$PREFIX/bin/swipl" ] && version_ok "$PREFIX/bin/swipl"; then
  log "using cached build $PREFIX"
  echo "$PREFIX/bin"
  exit 0
fi

# apt candidate version, e.g. 9.2.9+dfsg-2 -> 90209
if [ $apt_updated -eq 0 ]; then $SUDO apt-get update -qq >&2; apt_updated=1; fi
cand=$(apt-cache policy swi-prolog-nox 2>/dev/null | sed -n 's/^ *Candidate: *//p' | sed 's/^[0-9]*://')
cand_num=$(echo "$cand" | sed 's/[+~-].*//' | awk -F. '{printf "%d", $1*10000+$2*100+$3}')
want=$(echo "$MIN_VERSION" | awk -F. '{printf "%d", $1*10000+$2*100+$3}')
if [ -n "$cand_num" ] && [ "$cand_num" -ge "$want" ]; then
  apt_install swi-prolog-nox
  dirname "$(command -v swipl)"
  exit 0
fi

log "apt offers SWI-Prolog ${cand:-none}, older than $MIN_VERSION: building the newer Debian source package"
apt_install ca-certificates build-essential cmake ninja-build pkg-config libgmp-dev libssl-dev \
  zlib1g-dev libarchive-dev libreadline-dev libedit-dev libpcre2-dev libyaml-dev \
  libncurses-dev uuid-dev libffi-dev python3-dev dpkg-dev

# The source URI is the one this system already uses for its main archive (never hard-coded).
uri=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  uri=$(awk '/^URIs:/{u=$2} /^Suites:/{ if ($0 !~ /security/ && u != "") {print u; exit} }' "$f")
  [ -n "$uri" ] && break
done
if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
  uri=$(awk '$1=="deb" && $0 !~ /security/ {for(i=2;i<=NF;i++) if ($i ~ /:\/\//) {print $i; exit}}' /etc/apt/sources.list)
fi
[ -n "$uri" ] || { log "cannot find the system's apt archive URI"; exit 1; }

work="$CACHE/build"
mkdir -p "$work/lists/partial" "$work/parts" "$work/src"
echo "deb-src $uri trixie main" > "$work/parts/trixie-src.list"
aptopts=(-o Dir::Etc::sourcelist=/dev/null -o Dir::Etc::sourceparts="$work/parts"
         -o Dir::State::Lists="$work/lists" -o APT::Sandbox::User=root)
log "fetching the swi-prolog source package (trixie)"
apt-get "${aptopts[@]}" update -qq >&2 || true
( cd "$work/src" && apt-get "${aptopts[@]}" source --download-only swi-prolog >&2 ) || true
tarball=$(ls "$work"/src/swi-prolog_*.orig.tar.* 2>/dev/null | head -n 1)
[ -n "$tarball" ] || { log "no swi-prolog .orig tarball was downloaded"; exit 1; }

srcdir="$work/swipl-src"
rm -rf "$srcdir" && mkdir -p "$srcdir"
tar -xf "$tarball" -C "$srcdir" --strip-components=1
log "building $(basename "$tarball") into $PREFIX (a few minutes)"
cmake -S "$srcdir" -B "$srcdir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$PREFIX" -DSWIPL_PACKAGES_X=OFF -DSWIPL_PACKAGES_JAVA=OFF \
  -DSWIPL_PACKAGES_ODBC=OFF -DSWIPL_PACKAGES_BDB=OFF -DINSTALL_DOCUMENTATION=OFF \
  -DBUILD_TESTING=OFF >&2
ninja -C "$srcdir/build" >&2
ninja -C "$srcdir/build" install >&2
rm -rf "$srcdir"
version_ok "$PREFIX/bin/swipl" || { log "the build did not produce a working swipl"; exit 1; }
echo "$PREFIX/bin"
