#!/usr/bin/env bash
# Install the Debian packages otg needs, if any is missing (run as root on Debian 12).
set -euo pipefail
pkgs=(g++ cmake make libeigen3-dev libboost-dev librapidcheck-dev nlohmann-json3-dev graphviz
      googletest libgtest-dev libbenchmark-dev pkg-config chromium python3 python3-jsonschema)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "otg: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# Node.js and npm (for the browser test of the report) come with the machine image; install
# Debian's only where they are missing.
if ! command -v npm >/dev/null 2>&1; then
  echo "otg: installing nodejs npm"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm
fi
