#!/usr/bin/env bash
# Installs the Debian 12 packages grainsweep builds and tests against, only those missing.
# Idempotent: when everything is present it only runs dpkg queries (well under a second).
set -euo pipefail
# python3-matplotlib and python3-numpy: `grainsweep report` draws its figures with them.
packages=(cmake g++ make libtbb-dev libeigen3-dev libhdf5-dev nlohmann-json3-dev libcli11-dev
  libboost-dev libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy)
if [ "${GRAINSWEEP_WITH_LIGGGHTS:-0}" = 1 ]; then packages+=(liggghts openmpi-bin); fi
# A one-machine Slurm for the cluster test (scripts/local-slurm.sh starts it by hand, with its
# own configuration). Not by default: on a machine that runs systemd, the packages enable their
# daemons.
if [ "${GRAINSWEEP_WITH_SLURM:-0}" = 1 ]; then packages+=(slurmctld slurmd slurm-client munge); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "installing: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
