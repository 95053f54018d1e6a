#!/usr/bin/env bash
# Installs the Debian 12 packages mot3d needs, only those missing. Idempotent. slurm-wlm, slurmdbd,
# munge and mariadb-server are for the Slurm tests (tests/slurm), which configure and run their
# own one-node cluster with accounting (scripts/slurm-local.sh) and use none of the system
# services these packages install (on a machine with systemd, Debian starts munge and MariaDB
# after installing them; stop or disable them if you do not want them).
set -euo pipefail
pkgs=(build-essential cmake ccache pkg-config
      libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
      libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libsimdjson-dev
      libpcl-dev libflann-dev liblz4-dev libvtk9-dev libosmesa6-dev libdeflate-dev
      libavcodec-dev libavformat-dev libswscale-dev libavutil-dev poppler-utils libxml2-utils jq
      libqpdf-dev fonts-urw-base35 strace slurm-wlm slurmdbd munge mariadb-server
      pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-setuptools python3-dev python3-pip)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then echo "install-deps: all packages present"; exit 0; fi
echo "install-deps: installing ${missing[*]}"
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
