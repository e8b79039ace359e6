#!/usr/bin/env bash
# VoxLab set-up for a fresh Debian 12 machine: installs the Debian packages VoxLab needs (only
# those missing), configures and builds, then runs the viewer or the tests.
#   scripts/setup.sh run [viewer args]   build, then start the viewer (default: the head CT)
#   scripts/setup.sh test                build, then run the whole test suite with ctest
#   scripts/setup.sh build               build only
#   scripts/setup.sh asan [ctest args]   the asan preset (AddressSanitizer + UBSan): builds the
#                                        core, io and app tests only and runs those labels
#   scripts/setup.sh fuzz [SECONDS]      the fuzz preset (clang-14, libFuzzer): builds the
#                                        harnesses in fuzz/, runs each SECONDS (30) on its corpus
# Without a display the viewer renders one screenshot (voxlab-screenshot.png) and the tests run
# under Xvfb. VOXLAB_PRESET selects the CMake preset (default: release).
set -euo pipefail
cd "$(dirname "$0")/.."

action=${1:-run}
[ $# -gt 0 ] && shift
preset=${VOXLAB_PRESET:-release}

packages=(cmake ninja-build g++ pkg-config
  qt6-base-dev libqt6opengl6-dev libvtk9-dev libvtk-dicom-dev catch2 zlib1g-dev libhwy-dev
  xvfb xauth libgl1-mesa-dri
  invesalius-examples mricron-data)
# libFuzzer and its sanitizer runtimes: only for the fuzz action.
if [ "$action" = fuzz ]; then packages+=(clang-14 libclang-rt-14-dev); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "voxlab setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

with_display() {
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1200x24" "$@"; fi
}

case "$action" in
  asan)
    cmake --preset asan >/dev/null
    cmake --build --preset asan -j "${VOXLAB_JOBS:-2}" --target voxlab_core_tests voxlab_io_tests voxlab_app_tests
    # Any sanitizer report fails its test (UBSan included); leaks that are not ours are listed,
    # with the reason, in .ci/lsan.supp.
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
    export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/.ci/lsan.supp:print_suppressions=1}
    with_display ctest --preset asan -L "core|io|app" "$@"
    exit ;;
  fuzz) exec scripts/run-fuzzers.sh "${1:-30}" ;;
esac

cmake --preset "$preset" >/dev/null
# Two parallel jobs at most: VTK-heavy translation units need about 1 GB each.
cmake --build --preset "$preset" -j "${VOXLAB_JOBS:-2}"

case "$action" in
  run) exec build/"$preset"/bin/voxlab "$@" ;;
  test) with_display ctest --preset "$preset" "$@" ;;
  build) ;;
  *) echo "usage: scripts/setup.sh run|test|build|asan|fuzz" >&2; exit 2 ;;
esac
