#!/usr/bin/env bash
# Seed corpora for the libFuzzer harnesses in fuzz/, one folder per harness under CORPUS (default
# build/fuzz/corpus): what our own writers make (voxlab_fuzz_seeds: sessions, the built-in
# presets, .fld volumes, folder trees of vtk-dicom's DICOM files) and small hand-written valid headers of the other formats. Nothing is
# copied from elsewhere. Needs the fuzz build (cmake --preset fuzz && cmake --build --preset fuzz).
#   scripts/make-fuzz-corpus.sh [CORPUS]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/fuzz/corpus}
seeds=build/fuzz/bin/voxlab_fuzz_seeds
[ -x "$seeds" ] || { echo "make-fuzz-corpus: $seeds missing: cmake --build --preset fuzz" >&2; exit 2; }
mkdir -p "$out"/{fld_header,tar_gz,plist,metaimage_header,nrrd_header,nifti_header,nifti_gz_header,vti_header,legacy_vtk_header,inv3_reader,dicom_scan,session,preset}
ASAN_OPTIONS=detect_leaks=0 "$seeds" "$out"

# 24 bytes of samples (4 x 3 x 2 uchar) for the raw formats.
raw() { head -c 24 /dev/zero | tr '\0' '\101'; }

# AVS field with a comment and spacing keys (the writer's files are the other seeds).
{ printf '# AVS field file\n# made by hand\nndim=3\ndim1=4\ndim2=3\ndim3=2\nnspace=3\nveclen=1\n'
  printf 'data=byte\nfield=uniform\n\f\f'; raw; } > "$out/fld_header/commented.fld"

plist='<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE plist PUBLIC "-//Apple//DTD PLIST 1.0//EN" "http://www.apple.com/DTDs/PropertyList-1.0.dtd">
<plist version="1.0">
<dict>
  <key>name</key><string>seed</string>
  <key>modality</key><string>CT</string>
  <key>matrix_shape</key><array><integer>2</integer><integer>3</integer><integer>4</integer></array>
  <key>spacing</key><array><real>0.5</real><real>0.5</real><real>1.25</real></array>
  <key>window_width</key><real>400.0</real>
  <key>compressed</key><false/>
  <key>scalar_range</key><array><integer>-1024</integer><integer>3071</integer></array>
  <key>date</key><date>2020-01-01T00:00:00Z</date>
  <key>nested</key><dict><key>inner</key><true/></dict>
</dict>
</plist>'
printf '%s\n' "$plist" > "$out/plist/main.plist"
printf '<plist version="1.0"><array><string>a</string><integer>1</integer></array></plist>\n' > "$out/plist/array.plist"

# An .inv3-like tar.gz: a project folder with main.plist and a small member.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/proj"
printf '%s\n' "$plist" > "$tmp/proj/main.plist"
raw > "$tmp/proj/matrix.dat"
tar -C "$tmp" --owner=0 --group=0 --mtime=@0 -cf - proj | gzip -n > "$out/tar_gz/project.inv3"
tar -C "$tmp/proj" --owner=0 --group=0 --mtime=@0 -cf - main.plist | gzip -n > "$out/tar_gz/one.inv3"

# A real InVesalius project: main.plist with the matrix dict Inv3Reader needs (shape z, y, x of
# 2 x 3 x 4 uint8, the 24 bytes of matrix.dat) and a mask member it lists but skips.
inv3plist='<?xml version="1.0" encoding="UTF-8"?>
<plist version="1.0">
<dict>
  <key>name</key><string>seed</string>
  <key>modality</key><string>CT</string>
  <key>window_level</key><real>40.0</real>
  <key>window_width</key><real>400.0</real>
  <key>spacing</key><array><real>0.5</real><real>0.5</real><real>1.25</real></array>
  <key>matrix</key><dict>
    <key>dtype</key><string>uint8</string>
    <key>filename</key><string>matrix.dat</string>
    <key>shape</key><array><integer>2</integer><integer>3</integer><integer>4</integer></array>
  </dict>
  <key>surfaces</key><dict><key>0</key><string>surface_0.plist</string></dict>
</dict>
</plist>'
mkdir -p "$tmp/inv3"
printf '%s\n' "$inv3plist" > "$tmp/inv3/main.plist"
raw > "$tmp/inv3/matrix.dat"
printf 'mask' > "$tmp/inv3/mask_0.dat"
tar -C "$tmp" --owner=0 --group=0 --mtime=@0 -cf "$tmp/inv3.tar" inv3
gzip -n -c "$tmp/inv3.tar" > "$out/tar_gz/inv3.inv3"
# inv3_reader and nifti_gz_header read one selector byte first (fuzz/FuzzGzip.h): 1 gzips the
# rest in the harness, 0 writes it as it is (here: already gzipped).
{ printf '\001'; cat "$tmp/inv3.tar"; } > "$out/inv3_reader/tar"
{ printf '\000'; cat "$out/tar_gz/inv3.inv3"; } > "$out/inv3_reader/inv3"
{ printf '\000'; cat "$out/tar_gz/project.inv3"; } > "$out/inv3_reader/no-matrix"

# MetaImage: local data, and a header naming a data file.
{ printf 'ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 1 2\nOffset = 0 0 0\n'
  printf 'ElementType = MET_UCHAR\nElementDataFile = LOCAL\n'; raw; } > "$out/metaimage_header/local.mhd"
printf 'ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\nDimSize = 4 3 2\nElementType = MET_SHORT\nElementDataFile = volume.raw\n' \
  > "$out/metaimage_header/external.mhd"
{ printf 'ObjectType = Image\nNDims = 2\nDimSize = 4 6\nElementType = MET_UCHAR\nCompressedData = True\n'
  printf 'CompressedDataSize = 11\nElementDataFile = LOCAL\n'; raw | gzip -n | head -c 11; } > "$out/metaimage_header/compressed.mhd"

# NRRD: attached raw, attached gzip, detached.
{ printf 'NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\nspacings: 1 1 2\nencoding: raw\n\n'; raw; } > "$out/nrrd_header/raw.nrrd"
{ printf 'NRRD0004\n# comment\ntype: short\ndimension: 3\nsizes: 2 3 2\nendian: little\nencoding: gzip\n\n'; raw | gzip -n; } > "$out/nrrd_header/gzip.nrrd"
printf 'NRRD0005\ntype: float\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: volume.raw\n\n' > "$out/nrrd_header/detached.nrrd"

# NIfTI-1 single file: 348-byte header, 4 bytes of extension flag, 24 uchar voxels.
perl -e 'my $h = pack("l<", 348) . ("\0" x 36) . pack("s<8", 3, 4, 3, 2, 1, 1, 1, 1)
  . ("\0" x 14) . pack("s<s<", 2, 8) . pack("s<", 0) . pack("f<8", 1, 1, 1, 2, 1, 1, 1, 1)
  . pack("f<", 352); $h .= "\0" x (344 - length($h)); print $h, "n+1\0", "\0" x 4, "A" x 24;' \
  > "$out/nifti_header/byte.nii"
perl -e 'my $h = pack("l<", 348) . ("\0" x 36) . pack("s<8", 3, 2, 2, 2, 1, 1, 1, 1)
  . ("\0" x 14) . pack("s<s<", 16, 32) . pack("s<", 0) . pack("f<8", 1, 1, 1, 1, 1, 1, 1, 1)
  . pack("f<", 352); $h .= "\0" x (344 - length($h)); print $h, "n+1\0", "\0" x 4, "\0" x 32;' \
  > "$out/nifti_header/float.nii"

for f in byte float; do
  { printf '\001'; cat "$out/nifti_header/$f.nii"; } > "$out/nifti_gz_header/$f"
  { printf '\000'; gzip -n -c "$out/nifti_header/$f.nii"; } > "$out/nifti_gz_header/$f.gz"
done

# VTI: ASCII data, and appended raw data.
cat > "$out/vti_header/ascii.vti" <<'VTI'
<?xml version="1.0"?>
<VTKFile type="ImageData" version="0.1" byte_order="LittleEndian">
  <ImageData WholeExtent="0 1 0 1 0 1" Origin="0 0 0" Spacing="1 1 1">
    <Piece Extent="0 1 0 1 0 1">
      <PointData Scalars="s">
        <DataArray type="UInt8" Name="s" format="ascii">0 1 2 3 4 5 6 7</DataArray>
      </PointData>
    </Piece>
  </ImageData>
</VTKFile>
VTI
{ printf '<?xml version="1.0"?>\n<VTKFile type="ImageData" version="1.0" byte_order="LittleEndian" header_type="UInt32">\n'
  printf '  <ImageData WholeExtent="0 3 0 2 0 1" Origin="0 0 0" Spacing="1 1 1">\n    <Piece Extent="0 3 0 2 0 1">\n'
  printf '      <PointData Scalars="s">\n        <DataArray type="UInt8" Name="s" format="appended" offset="0"/>\n'
  printf '      </PointData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding="raw">\n   _'
  printf '\x18\x00\x00\x00'; raw; printf '\n  </AppendedData>\n</VTKFile>\n'; } > "$out/vti_header/appended.vti"

# Legacy VTK structured points: ASCII and binary.
printf '# vtk DataFile Version 3.0\nseed\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 8\nSCALARS s unsigned_char 1\nLOOKUP_TABLE default\n0 1 2 3 4 5 6 7\n' \
  > "$out/legacy_vtk_header/ascii.vtk"
{ printf '# vtk DataFile Version 3.0\nseed\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 3 2\nASPECT_RATIO 1 1 2\nORIGIN 0 0 0\nPOINT_DATA 24\nSCALARS s unsigned_char\nLOOKUP_TABLE default\n'
  raw; printf '\n'; } > "$out/legacy_vtk_header/binary.vtk"

echo "make-fuzz-corpus: $(find "$out" -type f | wc -l) seeds in $out"
