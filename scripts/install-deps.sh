#!/usr/bin/env bash
# Installs the Debian 12 packages c2f builds against (docs/design.md §3) when they are missing.
# Idempotent and non-interactive: it runs `apt-get update` only when something must be installed.
#
#   --slurm  also Debian's Slurm (slurm-wlm: slurmctld, slurmd, the client commands) and munge,
#            for the local single-node cluster of scripts/slurm-local.sh and the Slurm acceptance
#            test (docs/cluster.md). c2f itself never needs them: `--slurm DIR` only writes files.
set -euo pipefail

with_slurm=0
for arg in "$@"; do
  case "$arg" in
    --slurm) with_slurm=1 ;;
    *) echo "install-deps: unknown option '$arg' (known: --slurm)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config
  libeigen3-dev       # geometry
  libopencv-dev       # rendering, vision, ml, video
  libode-dev          # physics (double precision)
  libsqlite3-dev sqlite3  # trial database (sqlite3 CLI for users' queries)
  libtinyxml2-dev     # tree, scene and catalogue XML
  libcli11-dev        # command line
  libfmt-dev          # formatting
  nlohmann-json3-dev  # --json output
  libzmq3-dev cppzmq-dev  # Groot2's live monitor (c2f run --groot)
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev    # benchmarks
  libxml2-utils       # xmllint: the test that every shipped XML file is well-formed
  clang-format        # scripts/check-format.sh: the CI check of the C++ formatting (.clang-format)
)
if [ "$with_slurm" -eq 1 ]; then
  packages+=(slurm-wlm munge)  # --slurm: scripts/slurm-local.sh, the Slurm acceptance test
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: missing: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=sudo
  else
    echo "install-deps: these packages must be installed, which needs root." >&2
    echo "  run as root:  apt-get install -y ${missing[*]}" >&2
    exit 2
  fi
else
  SUDO=
fi

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${#missing[@]} packages"
