#!/usr/bin/env bash
# Seed corpora and dictionaries of the fuzz targets from inputs/ (fuzz/make_corpus.py):
#   bash fuzz/make_corpus.sh [OUT_DIR]     (default build-asan/fuzz)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
exec python3 "$root/fuzz/make_corpus.py" "${1:-$root/build-asan/fuzz}"
