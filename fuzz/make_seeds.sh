#!/usr/bin/env bash
# Writes the seed inputs of the fuzz targets into OUT/fuzz_images and OUT/fuzz_text:
#   fuzz/make_seeds.sh OUT
# Small images of every kind the decoder takes (PNG gray/gray+alpha/RGB/RGBA/palette, 8 and 16
# bits, 1-bit, interlaced; JPEG baseline/progressive, gray, 4:2:0 and 4:4:4; Radiance .hdr flat
# and run-length), one-file environments (panorama, crosses, strips, .hdr), framed the way
# fuzz_images.cpp reads them, and command lines and URL queries for fuzz_text.cpp. Made with
# ImageMagick (scripts/setup installs it), deterministic for a given ImageMagick.
set -euo pipefail
out=${1:?usage: make_seeds.sh OUT}
images=$out/fuzz_images
text=$out/fuzz_text
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$images" "$text"

noise() { convert -seed "$1" -size "$2" xc: +noise Random "${@:3}"; }
byte() { printf "\\$(printf %03o "$1")"; }
u16() { byte $(($1 & 255)); byte $(($1 >> 8)); }

# The images, each one file of mode 0 (the first byte picks the mode).
noise 1 16x16 -depth 8 PNG24:"$work/rgb.png"
noise 2 16x16 -alpha set -channel A -evaluate set 50% +channel -depth 8 PNG32:"$work/rgba.png"
noise 3 12x12 -colorspace Gray -define png:color-type=0 -define png:bit-depth=8 "$work/gray.png"
noise 4 16x16 -colorspace Gray -define png:color-type=0 -define png:bit-depth=16 "$work/gray16.png"
noise 5 8x8 -depth 16 PNG64:"$work/rgba16.png"
convert -size 16x16 gradient:red-blue -colors 7 PNG8:"$work/palette.png"
convert -size 16x16 pattern:checkerboard -monochrome "$work/mono.png"
noise 6 17x9 -interlace PNG -depth 8 PNG24:"$work/interlaced.png"
noise 12 16x16 -colorspace Gray -alpha set -channel A -evaluate set 70% +channel -define png:color-type=4 -define png:bit-depth=8 "$work/graya.png"
noise 7 16x16 -quality 90 -sampling-factor 4:4:4 "$work/rgb444.jpg"
noise 8 24x16 -quality 70 -sampling-factor 4:2:0 "$work/rgb420.jpg"
noise 9 16x16 -colorspace Gray -quality 80 "$work/gray.jpg"
noise 10 16x24 -interlace JPEG -quality 75 "$work/progressive.jpg"
noise 11 9x13 -quality 50 -sampling-factor 2x1 "$work/odd.jpg"
# Radiance .hdr: ImageMagick writes new-style run-length scanlines where the width allows (8 to
# 32767), flat ones otherwise; the values go above 1.
noise 13 16x8 -evaluate multiply 4 HDR:"$work/rle.hdr"
noise 14 5x3 HDR:"$work/flat.hdr"
convert -size 40x20 gradient:white-black -evaluate multiply 20 HDR:"$work/gradient.hdr"
for file in "$work"/*.png "$work"/*.jpg "$work"/*.hdr; do
  { byte 0; cat "$file"; } >"$images/image-$(basename "$file")"
done

# One file as the environment (mode 0 with bit 2): the limits byte, then a panorama, cross or strip.
noise 15 32x16 -depth 8 PNG24:"$work/panorama.png"
noise 16 16x12 -quality 90 "$work/cross.jpg"
noise 17 12x16 -depth 8 PNG24:"$work/vertical-cross.png"
noise 18 24x4 -depth 8 PNG24:"$work/strip.png"
noise 19 4x24 -quality 90 "$work/vertical-strip.jpg"
noise 20 32x16 -evaluate multiply 3 HDR:"$work/panorama.hdr"
for file in "$work"/panorama.png "$work"/cross.jpg "$work"/vertical-cross.png "$work"/strip.png \
            "$work"/vertical-strip.jpg "$work"/panorama.hdr "$work/gradient.hdr"; do
  { byte 4; byte 0; cat "$file"; } >"$images/environment-$(basename "$file")"
done
{ byte 4; byte 0x12; cat "$work/panorama.hdr"; } >"$images/environment-small-limits.hdr"

# Normal maps (mode 1): limits byte 0 (no device limit) and 0x05 (16-pixel device limit).
{ byte 1; byte 0; cat "$work/rgb.png"; } >"$images/normal-rgb.png"
{ byte 1; byte 5; cat "$work/progressive.jpg"; } >"$images/normal-progressive.jpg"

# Six faces (mode 2): five lengths, then the faces back to back.
faces() {
  local name=$1 choice=$2
  shift 2
  {
    byte 2
    byte "$choice"
    for face in "${@:1:5}"; do u16 "$(stat -c %s "$face")"; done
    cat "$@"
  } >"$images/$name"
}
for i in 0 1 2 3 4 5; do
  noise $((20 + i)) 16x16 -depth 8 PNG24:"$work/face$i.png"
  noise $((30 + i)) 16x16 -quality 85 "$work/face$i.jpg"
done
faces cube-png 0 "$work"/face{0,1,2,3,4,5}.png
faces cube-jpg-flipped 0x20 "$work"/face{0,1,2,3,4,5}.jpg
faces cube-mixed 0x01 "$work"/face0.png "$work"/face1.jpg "$work"/face2.png "$work"/face3.jpg "$work"/face4.png "$work"/face5.jpg
faces cube-not-square 0 "$work"/face{0,1,2,3,4}.png "$work/odd.jpg"

# A folder (mode 3): records of (name selector, 16-bit length, contents). Selector 4*i + layout is
# face i of that layout with .png; +24 gives .jpg, +48 .jpeg (see known_name()).
folder() {
  local name=$1 layout=$2 offset=$3 extension=$4
  {
    byte 3
    byte 0
    for i in 0 1 2 3 4 5; do
      byte $((4 * i + layout + offset))
      u16 "$(stat -c %s "$work/face$i.$extension")"
      cat "$work/face$i.$extension"
    done
  } >"$images/$name"
}
folder folder-posx-png 0 0 png
folder folder-px-jpg 1 24 jpg
folder folder-right-jpeg 2 48 jpg
folder folder-course-png 3 0 png

# Text: single values (mode 0), command lines split at NUL (mode 1), URL queries (mode 2).
value() { { byte 0; printf '%s' "$2"; } >"$text/value-$1"; }
value float 1.5
value negative -3
value exponent 2.5e-1
value vector 0,0,3
value size 512x512
value part 4
value part5 5
value ior 2.4
value dispersion 0.05
value switch off
value bool true
value big 99999999999
argv() {
  local name=$1
  shift
  {
    byte 1
    printf '%s' "$1"
    shift
    for word in "$@"; do printf '\0%s' "$word"; done  # NUL between words, none at the end
  } >"$text/argv-$name"
}
argv render --part 3 --size 256x256 --eye=1,2,3 --target 0,0,0 --up 0,1,0 --output out.png
argv camera --fovy 60 --near 0.5 --far 20 --subdivisions 4 --cubemap textures/sky --normalmap n.png
argv help --help
argv glass --part 5 --ior 1.5 --dispersion 0.05 --fresnel on --roughness 0.5 --mipmaps on --output out.png
argv glass-edge --part 5 --ior 1.05 --dispersion 0.05 --fresnel off
argv glass-refused --part 5 --ior 1.1 --dispersion 0.2
query() { { byte 2; printf '%s' "$2"; } >"$text/query-$1"; }
query page 'part=4&size=640x480&animate=1'
query camera 'eye=0,1,3&target=0,0,0&up=0,1,0&fovy=50&near=0.1&far=100'
query textures 'cubemap=textures/debug&normalmap=textures/normalmap.png&subdivisions=5'
query glass 'part=5&ior=2.4&dispersion=0.2&fresnel=0&roughness=0.25&mipmaps=1'
query surface 'part=3&roughness=1&mipmaps=on'
echo "fuzz seeds: $(ls "$images" | wc -l) in $images, $(ls "$text" | wc -l) in $text"
