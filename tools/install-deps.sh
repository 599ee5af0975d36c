#!/usr/bin/env bash
# tools/install-deps.sh [LIST]: make sure every Debian package in LIST (default:
# debian-packages.txt beside this folder; one name a line, `#` starts a comment) is installed.
# Nothing missing: prints nothing and exits 0. As root: `apt-get update` and
# `apt-get install -y --no-install-recommends` of exactly the missing ones, saying which.
# Otherwise: prints the sudo command to run and exits 1. Called by `make -f Makefile.shots deps`.
set -euo pipefail

list=${1:-"$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/debian-packages.txt"}
if [[ ! -r $list ]]; then
  echo "install-deps: cannot read the package list $list" >&2
  exit 1
fi

mapfile -t packages < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$list" | grep -v '^$')
if ((${#packages[@]} == 0)); then exit 0; fi

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "install-deps: no dpkg-query here (not Debian?); cannot check the packages in $list." >&2
  echo "install-deps: continuing; CMake will say what it cannot find. Needed: ${packages[*]}" >&2
  exit 0
fi

# One dpkg-query call for all of them; an unknown package prints nothing on stdout.
declare -A installed=()
while IFS=' ' read -r name status; do
  [[ $status == "install ok installed" ]] && installed[${name%%:*}]=1
done < <(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null || true)

missing=()
for package in "${packages[@]}"; do
  [[ -n ${installed[$package]:-} ]] || missing+=("$package")
done
if ((${#missing[@]} == 0)); then exit 0; fi

if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing Debian packages: ${missing[*]}" >&2
  echo "install-deps: install them (needs root), then run make again:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing missing Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}" </dev/null
echo "install-deps: installed ${missing[*]}"
