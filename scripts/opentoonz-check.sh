#!/usr/bin/env bash
# A manual check, never run by CI or CTest: load what ToonAlgo writes with OpenToonz's own code.
# Builds the part of OpenToonz that reads a level — tnzcore (vector images, strokes, regions, palettes)
# and the image library's .pli reader (TLevelReaderPli / ParsedPli) — from OpenToonz's public source,
# outside the repository, at low priority; links tests/opentoonz_check/ot_load_pli.cpp against it;
# writes ToonAlgo's outputs (a level from a JSON drawing, a vectorized page, inbetweens of pare.pli and
# hook.pli and of a scene's column, a denoised bubb2.pli) and prints, per level and frame, what
# OpenToonz loads beside what `toonalgo info --json` reads.
#
# Usage: scripts/opentoonz-check.sh [BUILD_DIR]     (default /work/otbuild; ~1 h of one core at first)
#   OT_SRC=DIR  an OpenToonz checkout (default: a shallow clone of github.com/opentoonz/opentoonz in BUILD_DIR)
#   TOONALGO=PATH  the toonalgo binary (default build/ci/bin/toonalgo)
#   JOBS=N      parallel compiles (default 1)
# Needs (locally only, not in scripts/install-deps.sh): qtbase5-dev libqt5opengl5-dev liblz4-dev
# libglu1-mesa-dev libjpeg-dev freeglut3-dev.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-/work/otbuild}"
toonalgo="${TOONALGO:-$repo/build/ci/bin/toonalgo}"
mkdir -p "$build"
cd "$build"

if [ ! -d toonz/sources/common ]; then
    src="${OT_SRC:-}"
    if [ -z "$src" ]; then
        git clone --depth 1 https://github.com/opentoonz/opentoonz.git src
        src="$build/src"
    fi
    if [ -d "$src/.git" ] || git -C "$src" rev-parse --git-dir >/dev/null 2>&1; then
        git -C "$src" archive --format=tar HEAD toonz/sources/common toonz/sources/include toonz/sources/image toonz/sources/tnzcore/CMakeLists.txt | tar -x -C "$build"
    else
        mkdir -p toonz/sources && cp -r "$src/toonz/sources/"{common,include,image,tnzcore} toonz/sources/
    fi
fi

# tnzcore's sources as its CMakeLists.txt lists them, less sound, PSD, IPC and movie settings, plus the
# .pli reader; the vector ones first.
S=toonz/sources
if [ ! -f core_srcs.txt ]; then
    {
        printf '%s\n' $S/image/pli/pli_io.cpp $S/image/pli/tags.cpp $S/image/pli/tiio_pli.cpp
        sed -n '/^set(SOURCES/,/^)/p' $S/tnzcore/CMakeLists.txt | grep '\.\./' | sed 's#^ *\.\./#toonz/sources/#' |
            grep -v -E 'tsound|psdlib|tipc|t32bitsrv|movsettings'
    } > all.txt
    # The reader's needs first; raster operations, image formats and other image kinds last.
    late='trop/|tiio/|ttoonzimage|tmeshimage|tmetaimage|tfont_qt|tinbetween|uncpath'
    for d in image/pli tvectorimage tvrender 'tgeometry|tcore/|tcolor/|tstream|tsystem|timage/|timage_io|tcontenthistory' .; do
        grep -E "$d" all.txt
    done | awk '!seen[$0]++' > ordered.txt
    { grep -v -E "$late" ordered.txt; grep -E "$late" ordered.txt; } > core_srcs.txt
fi

cat > Makefile <<'MAKE'
S := toonz/sources
SRCS := $(shell cat core_srcs.txt)
MOCH := $(S)/include/tundo.h $(S)/include/tthread.h $(S)/common/tcore/tthreadp.h $(S)/include/tmsgcore.h $(S)/include/tfunctorinvoker.h
MOCS := $(patsubst %.h,moc/%.moc.cpp,$(notdir $(MOCH)))
OBJS := $(patsubst %,obj/%.o,$(SRCS)) $(patsubst %.cpp,obj/%.o,$(MOCS))
QT := $(shell pkg-config --cflags Qt5Core Qt5Gui Qt5OpenGL Qt5Network Qt5Widgets)
INC := -I$(S)/include -I$(S)/common/tvectorimage -I$(S)/common/tvrender -I$(S)/common/tcore -I$(S)/image/pli -I$(S)/image -I$(S)/common/trop -I$(S)/common/tiio -I$(S)/common/flash
DEFS := -DLINUX -DTNZ_LITTLE_ENDIAN=1 -Dx64 -DQT_SHARED -DTNZCORE_EXPORTS -DTCOLOR_EXPORTS -DTGEOMETRY_EXPORTS -DTRASTER_EXPORTS -DTIMAGE_EXPORTS -DTSYSTEM_EXPORTS -DTVECTORIMAGE_EXPORTS -DTGL_EXPORTS -DTIMAGE_IO_EXPORTS -DTRASTERIMAGE_EXPORTS -DTMETAIMAGE_EXPORTS -DTVRENDER_EXPORTS -DTROP_EXPORTS -DTSTREAM_EXPORTS -DTSTRINGID_EXPORTS -DTVARIANT_EXPORTS -DTNZIMAGE_EXPORTS
CXXFLAGS := -std=c++17 -O0 -g0 -fPIC -w $(DEFS) $(INC) $(QT)
all: libotcore.a
moc/%.moc.cpp:
	@mkdir -p moc; /usr/lib/qt5/bin/moc $(DEFS) $(INC) $(filter %/$*.h,$(MOCH)) -o $@
obj/%.cpp.o: %.cpp
	@mkdir -p $(dir $@); $(CXX) $(CXXFLAGS) -c $< -o $@ 2> $@.err && rm -f $@.err || (echo FAIL $<; false)
obj/%.c.o: %.c
	@mkdir -p $(dir $@); $(CC) -O0 -fPIC -w $(DEFS) $(INC) -c $< -o $@ 2> $@.err && rm -f $@.err || (echo FAIL $<; false)
obj/moc/%.moc.o: moc/%.moc.cpp
	@mkdir -p obj/moc; $(CXX) $(CXXFLAGS) -c $< -o $@
# Whatever compiled: the harness's link pulls in only the objects it needs.
libotcore.a: $(OBJS)
	rm -f $@; ar rcs $@ $(wildcard $(OBJS))
MAKE
if [ -z "${SKIP_BUILD:-}" ]; then  # SKIP_BUILD=1: link with the objects already compiled
    echo "building OpenToonz's level reader in $build (nice 19, ${JOBS:-1} job(s)); failures are listed as FAIL"
    nice -n 19 make -k -j"${JOBS:-1}" 2>&1 | grep -E '^FAIL|Error' || true
fi
rm -f libotcore.a && ar rcs libotcore.a $(find obj -name '*.o')

libs="$(pkg-config --libs Qt5Core Qt5Gui Qt5OpenGL Qt5Network Qt5Widgets) -lglut -lGLU -lGL -llz4 -lz -ljpeg -lpthread"
flags="$(make -s -f - <<<'include Makefile
print: ; @echo $(CXXFLAGS)' print)"
# shellcheck disable=SC2086
nice -n 19 g++ $flags "$repo/tests/opentoonz_check/ot_load_pli.cpp" -o ot_load_pli \
    -Wl,--start-group libotcore.a -Wl,--end-group $libs

# ToonAlgo's outputs.
data="$repo/tests/data"
out="$build/outputs"
rm -rf "$out" && mkdir -p "$out"
lib="$data/opentoonz/library"
first() { find "$lib" -name "$1" | head -n 1; }
"$toonalgo" convert "$repo/samples/keys/arm_a.json" -o "$out/from_json.pli" --palette "$out/from_json.tpl" >/dev/null
# A filled disc with an unfilled square inside (one closed stroke), and one with a cell closed by two
# crossing strokes inside: ToonAlgo writes fill data for the disc only; OpenToonz computes the rest.
cat > "$out/holes.svg" <<'SVG'
<svg xmlns="http://www.w3.org/2000/svg" width="400" height="200">
  <circle cx="100" cy="100" r="80" fill="#6cf" stroke="#000" stroke-width="3"/>
  <rect x="70" y="70" width="60" height="60" fill="none" stroke="#000" stroke-width="3"/>
  <circle cx="300" cy="100" r="80" fill="#fc6" stroke="#000" stroke-width="3"/>
  <path d="M260 130 L300 60 L340 130" fill="none" stroke="#000" stroke-width="3"/>
  <path d="M250 110 L350 110" fill="none" stroke="#000" stroke-width="3"/>
</svg>
SVG
"$toonalgo" convert "$out/holes.svg" -o "$out/holes.pli" >/dev/null
"$toonalgo" render "$repo/samples/tabler/cat.svg" -o "$out/page.png" --scale 4 >/dev/null
"$toonalgo" vectorize "$out/page.png" -o "$out/vectorized.pli" >/dev/null
"$toonalgo" inbetween "$(first pare.pli)" --keys 1,2 --frames 3 -o "$out/pare_ib.pli" >/dev/null
"$toonalgo" inbetween "$(first hook.pli)" --keys 1,5,10 -o "$out/hook_ib.pli" >/dev/null
"$toonalgo" denoise "$(first bubb2.pli)" --window 3 -o "$out/bubb2_calm.pli" >/dev/null 2>&1
mkdir -p "$out/scene" && cp "$data/opentoonz/scenes/"* "$out/scene/" && chmod -R u+w "$out/scene"
"$toonalgo" inbetween "$out/scene/two_columns.tnz" --column 1 -o "$out/scene/two_columns_ib.tnz" >/dev/null
levels=("$out"/*.pli "$out"/scene/*.pli "$(first pare.pli)" "$(first bubb2.pli)")

echo
echo "level: frames | OpenToonz (strokes/control points/regions/sub-regions/filled) | ToonAlgo (strokes/filled)"
for l in "${levels[@]}"; do
    ot="$(./ot_load_pli "$l" 2>/dev/null | tail -n 1 || true)"
    ta="$("$toonalgo" info "$l" --json 2>/dev/null || echo '{}')"
    python3 - "$l" "$ot" "$ta" <<'PY'
import json, sys
path, ot, ta = sys.argv[1], json.loads(sys.argv[2]), json.loads(sys.argv[3])
name = path.split('/')[-1]
if 'error' in ot:
    print(f"{name}: OpenToonz FAILED: {ot['error']}"); sys.exit()
ours = {f['id']: f for f in ta.get('level', {}).get('frames', [])}
diff = 0
for f in ot['frames']:
    o = ours.get(f['id'], {})
    same = o.get('strokes') == f['strokes'] and o.get('filled_regions') == f['filled_regions']
    diff += not same
    print(f"  {name} frame {f['id']}: OT {f['strokes']}/{f['control_points']}/{f['regions']}/{f['sub_regions']}/{f['filled_regions']}"
          f" | TA {o.get('strokes')}/{o.get('filled_regions')}{'' if same else '   <-- differs'}")
print(f"{name}: {len(ot['frames'])} frames, {ot['styles']} styles loaded by OpenToonz; frames differing: {diff}")
PY
done
