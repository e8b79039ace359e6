#!/bin/sh
# `voxlab info` on hostile files, end to end: exit code 2 and one message naming the file and
# the reason (the Catch2 matrix in tests/app/test_bad_inputs.cpp covers every class through
# loadVolume; this covers the command line's exit code). Usage: cli_bad_inputs.sh VOXLAB
set -u
voxlab="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { # FILE REASON
  out=$("$voxlab" info "$dir/$1" 2>&1)
  rc=$?
  if [ "$rc" -ne 2 ]; then
    echo "FAIL $1: exit $rc (2 expected): $out"
    fail=1
    return
  fi
  case "$out" in
  *"cannot open '$dir/$1': "*"$2"*) echo "ok   $1: exit 2, $2" ;;
  *) echo "FAIL $1: '$out' lacks the file or '$2'"; fail=1 ;;
  esac
}
quiet() { # FILE REASON: as check, and stderr holds our message alone, none of VTK's echo
  err=$("$voxlab" info "$dir/$1" 2>&1 >/dev/null)
  rc=$?
  case "$rc:$err" in
  2:*"cannot open '$dir/$1': "*"$2"*) ;;
  *) echo "FAIL $1: exit $rc, stderr '$err' lacks the file or '$2'"; fail=1; return ;;
  esac
  case "$err" in
  *vtkXMLParser*|*"ERROR:"*|*"ERR|"*|*"Warning:"*|*".cxx"*) echo "FAIL $1: VTK's own output on stderr: $err"; fail=1 ;;
  *) echo "ok   $1: exit 2, stderr holds only our message" ;;
  esac
}
printf 'NDims = 3\nDimSize = -64 -64 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n' >"$dir/neg.mhd"
check neg.mhd "DimSize -64 is not a positive size"
printf 'NDims = 65536\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n' >"$dir/ndims.mhd"
check ndims.mhd "NDims = 65536"
printf 'NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = /etc/passwd\n' >"$dir/abs.mhd"
check abs.mhd "is an absolute path"
printf 'NRRD0004\n' >"$dir/magic.nrrd"
check magic.nrrd "no 'dimension' field"
printf 'NRRD0004\ntype: short\ndimension: 3\nsizes: 4 4' >"$dir/cut.nrrd"
check cut.nrrd "in the middle of a line"
mkfifo "$dir/pipe.nii" "$dir/pipe.fld"
check pipe.nii "not a regular file (a FIFO)"
check pipe.fld "not a regular file (a FIFO)"
ln -s /dev/zero "$dir/zero.nrrd"
check zero.nrrd "not a regular file (a character device)"
# Passes our header check, fails in VTK's XML parser (a helper of the reader, which VTK 9.1's
# logger echoed to stderr before VtkMessageCapture routed it): only our message may show.
cat >"$dir/mismatched.vti" <<'VTI'
<?xml version="1.0"?>
<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">
  <ImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1">
    <Piece Extent="0 1 0 1 0 1">
      <PointData Scalars="s">
        <DataArray type="UInt8" Name="s" format="ascii">0 1 2 3 4 5 6 7</DataArray>
      </PointData>
    </Pieces>
  </ImageData>
</VTKFile>
VTI
quiet mismatched.vti "mismatched tag"
exit $fail
