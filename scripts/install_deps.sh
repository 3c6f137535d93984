#!/usr/bin/env bash
# Installs the Debian packages Parallax needs to build, test and run, when any is missing.
# (rcssserver is not packaged in Debian; matches against it need a server built by hand.)
set -euo pipefail
packages=(g++ cmake make libboost-dev libboost-program-options-dev libboost-system-dev
  libeigen3-dev libgtest-dev libbenchmark-dev zlib1g-dev python3 parallel procps
  clang libclang-rt-14-dev nlohmann-json3-dev python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
fi
