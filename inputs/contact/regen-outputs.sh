#!/usr/bin/env bash
# Regenerates outputs/contact/<case>/ from inputs/contact/cases.txt. Run it only after a
# deliberate change of results and say why in the commit message:
# tests/programs/contact_program_test.cc compares against these outputs.
set -euo pipefail
cd "$(dirname "$0")/../.."
cmake --build --preset release >/dev/null
grep -v '^#' inputs/contact/cases.txt | while IFS= read -r line; do
  [ -z "$line" ] && continue
  name=${line%%:*}
  args=${line#*:}
  rm -rf "outputs/contact/$name"
  mkdir -p outputs/contact
  eval "./build/bin/railfreq-contact $args --out outputs/contact/$name" > "outputs/contact/$name.txt"
  mv "outputs/contact/$name.txt" "outputs/contact/$name/report.txt"
  python3 .ci/strip_timings.py "outputs/contact/$name/results.json"   # wall times: none kept
  echo "outputs/contact/$name"
done
