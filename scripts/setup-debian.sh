#!/usr/bin/env bash
# Install every Debian package BRITTLE-DEM needs, and enable source packages
# (deb-src) derived from this system's own apt sources, so the build can
# fetch Debian's LAMMPS source of the installed version (and Debian's
# liggghts source: scripts/build-liggghts-from-source.sh, which needs
# libfmt-dev and patch).
set -euo pipefail
[ "$(id -u)" -eq 0 ] || { echo "setup-debian.sh: run as root" >&2; exit 1; }

# deb-src entries: copy each enabled 'deb' entry of the system, as 'deb-src'.
src_list=/etc/apt/sources.list.d/brittle-dem-src.sources
if ! grep -rqs '^Types:.*deb-src' /etc/apt/sources.list.d/*.sources \
   && ! grep -qs '^deb-src' /etc/apt/sources.list /etc/apt/sources.list.d/*.list; then
  tmp=$(mktemp)
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    [ "$f" = "$src_list" ] && continue
    # deb822 stanzas: keep those whose Types include 'deb', switch them to deb-src
    awk 'BEGIN{RS=""; ORS="\n\n"} /(^|\n)Types:[^\n]*deb([ \t]|\n|$)/ && /debian/ {
           sub(/Types:[^\n]*/, "Types: deb-src"); print }' "$f" >> "$tmp"
  done
  if [ -f /etc/apt/sources.list ]; then
    grep -E '^deb[[:space:]]' /etc/apt/sources.list | grep debian \
      | sed 's/^deb[[:space:]]/deb-src /' > "${tmp}.list" || true
    if [ -s "${tmp}.list" ]; then
      cp "${tmp}.list" /etc/apt/sources.list.d/brittle-dem-src.list
    fi
    rm -f "${tmp}.list"
  fi
  if [ -s "$tmp" ]; then cp "$tmp" "$src_list"; fi
  rm -f "$tmp"
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends \
  lammps liblammps-dev python3-lammps libopenmpi-dev openmpi-bin \
  libeigen3-dev libsuitesparse-dev libopenblas0-pthread cmake g++ make pkg-config dpkg-dev \
  libgtest-dev googletest python3 python3-numpy python3-matplotlib python3-scipy \
  libfmt-dev patch
