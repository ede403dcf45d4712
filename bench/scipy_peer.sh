#!/usr/bin/env bash
# Issue 16, the peer benchmark (bench/scipy_peer.py): a plain scipy critical-speed scan of the
# Manchester vehicle 1 on railfreq's exported matrices, against railfreq-stability. Builds
# railfreq-stability, then runs the script with the first python3 that has numpy and scipy
# (the one on PATH, else Debian's /usr/bin/python3); installs nothing: without them it says
# which packages are missing (Debian: python3-numpy python3-scipy). Arguments go to the script.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build --preset release --target railfreq-stability >/dev/null
for py in python3 /usr/bin/python3; do
  if command -v "$py" >/dev/null && "$py" -c 'import numpy, scipy' 2>/dev/null; then
    exec "$py" bench/scipy_peer.py "$@"
  fi
done
echo "bench/scipy_peer.sh: no python3 with numpy and scipy; on Debian:" \
     "apt-get install -y python3-numpy python3-scipy" >&2
exit 1
