#!/bin/sh
# Builds the DEM benchmark (Release) and prints the DEM cost per particle per
# sub-step for 1e2 to 1e5 particles in a dense packing (doc/dem.md).
#
# Usage: scripts/benchmark_dem.sh [build-dir] [max-particles]
#   build-dir      default: <repo>/build-dem
#   max-particles  default: 100000
set -eu
repo=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$repo/build-dem}
max=${2:-100000}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" --target benchmark_dem -j1
echo "host: $(uname -n), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
"$build/benchmarks/dem/benchmark_dem" "$max"
