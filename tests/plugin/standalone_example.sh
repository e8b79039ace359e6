#!/bin/sh
# The example mapper plugin builds outside VoxLab's tree against the installed interface header
# alone, exports only its entry function, and the installed-style voxlab loads it.
# usage: standalone_example.sh VOXLAB_BUILD_DIR VOXLAB_SOURCE_DIR WORK_DIR VOXLAB_BINARY GENERATOR
set -eu
build=$1 src=$2 work=$3 voxlab=$4 generator=$5
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --component plugin-sdk --prefix "$work/prefix"
test -f "$work/prefix/include/voxlab/MapperPlugin.h"
cmake -S "$src/examples/mapper-plugin" -B "$work/build" -G "$generator" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/build"
so="$work/build/voxlab-aip.so"
exported=$(nm -D --defined-only "$so" | awk '$2 == "T" { print $3 }')
if [ "$exported" != "voxlab_mapper_plugin_v1" ]; then
  echo "expected only voxlab_mapper_plugin_v1 exported, got: $exported" >&2
  exit 1
fi
VOXLAB_PLUGIN_PATH="$work/build" "$voxlab" mappers | grep -F "from: $so"
echo "standalone example plugin: built, exports only its entry, loaded from $so"
