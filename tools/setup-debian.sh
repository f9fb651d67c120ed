#!/usr/bin/env bash
# Installs the Debian packages CSPH needs and enables Debian's source lists, from which the
# build fetches the pinned LAMMPS source package. Safe to run again: it only does what is missing.
set -euo pipefail

as_root=()
if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi

packages=(build-essential cmake ninja-build ccache git pkg-config dpkg-dev xz-utils
          libopenmpi-dev openmpi-bin libeigen3-dev libfftw3-dev libyaml-dev
          libgtest-dev googletest python3-numpy python3-matplotlib python3-yaml
          valgrind)    # valgrind: the instruction counts of the performance benchmark
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done

# deb-src entry derived from the first stanza of the system's deb822 sources (same mirror)
source_list=/etc/apt/sources.list.d/csph-deb-src.sources
need_update=0
if [ ! -f "$source_list" ]; then
  system_list=/etc/apt/sources.list.d/debian.sources
  uri=$(awk '/^URIs:/ {print $2; exit}' "$system_list")
  keyring=$(awk '/^Signed-By:/ {print $2; exit}' "$system_list")
  if [ -z "$uri" ]; then
    echo "setup-debian: no URIs line in $system_list; add a deb-src entry for lammps yourself" >&2
    exit 1
  fi
  printf 'Types: deb-src\nURIs: %s\nSuites: sid trixie\nComponents: main\nSigned-By: %s\n' \
    "$uri" "${keyring:-/usr/share/keyrings/debian-archive-keyring.gpg}" |
    "${as_root[@]}" tee "$source_list" > /dev/null
  need_update=1
fi
if ! ls /var/lib/apt/lists/*_source_Sources* > /dev/null 2>&1; then need_update=1; fi

if [ "$need_update" -eq 1 ] || [ "${#missing[@]}" -gt 0 ]; then
  "${as_root[@]}" apt-get update -q
fi
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup-debian: installing ${missing[*]}"
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
fi
