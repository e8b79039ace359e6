#!/usr/bin/env bash
# Renders docs/images/modes/*.png: every mode of VoxLab's ray caster (left) beside VTK's nearest
# equivalent (right: vtkFixedPointVolumeRayCastMapper in composite, MIP or MinIP) on the
# default head CT. Run after a release build:  scripts/make-mode-docs.sh [build/release]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release}/bin/voxlab
out=docs/images/modes
mkdir -p "$out"
render() { # name, our mode, VTK's mode, extra args...
  local name=$1 ours=$2 theirs=$3
  shift 3
  "$bin" render --mapper voxlab --mode "$ours" --right fixedpoint --right-mode "$theirs" \
    --size 800x400 --frames 0 --no-labels "$@" --out "$out/$name.png" | grep -E "^mapper"
}
render slicer slicer composite --preset ct-soft-tissue --no-shade
render mip mip mip --no-shade
render minip minip minip --preset mri --no-shade --input generated:sphere:128
render composite composite composite --no-shade
render composite-shaded composite composite --shade
render iso iso composite --shade
render iso-nearest iso composite --shade --interpolation nearest
render levoy levoy composite --shade
render cut-plane iso composite --shade --cut-plane 0,1,0,20 --back-mode composite
