#!/usr/bin/env bash
# A run under an address-space limit below the heap reservation of app/main.cpp (use_huge_pages
# reserves 1 GB of address space for its huge-page heap): the reservation must give way, not
# the run. Before the guard, `ulimit -v 900000` made this run end in std::bad_alloc (exit 1).
#   test_address_limit.sh SHELLSPH SOURCE_DIR
set -u
exe=$1 src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
ulimit -v 900000 || exit 77  # cannot set the limit here: skipped
"$exe" run "$src/cases/clamped_plate.json" -o "$out/plate.h5" > "$out/log" 2>&1
status=$?
if [[ $status -ne 0 ]] || ! grep -q "^status: converged" "$out/log"; then
  echo "shellsph run under ulimit -v 900000: exit $status"
  tail -5 "$out/log"
  exit 1
fi
echo "converged under a 900 MB address-space limit"
