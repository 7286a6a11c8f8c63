#!/usr/bin/env bash
# Installs the Debian 12 packages tsm-tune needs (idempotent; as root, or with sudo).
set -euo pipefail
PKGS=(build-essential cmake pkg-config libeigen3-dev libboost-dev nlohmann-json3-dev
      libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libnlopt-cxx-dev libceres-dev
      gnuplot-nox liborocos-kdl-dev libkdl-parser-dev liburdfdom-dev libconsole-bridge-dev libtinyxml2-dev libmujoco-dev
      libpagmo-dev libyaml-cpp-dev zlib1g-dev libliquid-dev libcsv-dev python3-dev pybind11-dev python3-pybind11
      python3-numpy python3-pytest python3-matplotlib parallel slurm-wlm munge ninja-build clang-14 lld-14 libfuzzer-14-dev
      chromium fonts-liberation python3-venv python3-pip python3-setuptools python3-wheel python3-mypy)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
