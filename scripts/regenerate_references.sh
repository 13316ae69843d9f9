#!/bin/sh
# Regenerates every regression reference (tests/regression/references/<case>.json) from
# the current build: runs each case in tests/regression/cases/ and stores its metrics,
# keeping the tolerances already in the files.
#
#   scripts/regenerate_references.sh [BUILD_DIR]      # default: build
#
# Do this only after a change that is meant to move results, then REVIEW the diff
# (git diff tests/regression/references) before committing: a regenerated reference
# accepts whatever the solver does now, bugs included.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
driver=$build/drivers/capillary-run
metrics=$build/tests/regression/capillary-frame-metrics
ninja -C "$build" capillary-run capillary-frame-metrics
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for case in "$root"/tests/regression/cases/*.yaml; do
    /usr/bin/python3 "$root/tests/regression/run_case.py" --driver "$driver" \
        --frame-metrics "$metrics" --regenerate "$case"
done
cat >&2 <<MSG

************************************************************************************
*  REGRESSION REFERENCES REGENERATED from $(git -C "$root" rev-parse --short HEAD) (plus uncommitted changes, if any).
*  They now accept whatever the current solver does. REVIEW before committing:
*      git diff $root/tests/regression/references
*  and say in the commit message why the results moved.
************************************************************************************
MSG
