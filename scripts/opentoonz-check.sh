#!/usr/bin/env bash
# A manual check, never run by CI or CTest: load what ToonAlgo writes with OpenToonz's own code.
# Builds, from OpenToonz's public source, outside the repository, at low priority:
#  - levels: tnzcore (vector images, strokes, regions, palettes) and the image library's .pli reader
#    (TLevelReaderPli / ParsedPli), linked with tests/opentoonz_check/ot_load_pli.cpp;
#  - scenes (SCENES=1): also tnzbase, tnzext and toonzlib (ToonzScene::load, TXsheet, levels), linked
#    with tests/opentoonz_check/ot_load_tnz.cpp.
# Then writes ToonAlgo's outputs (a level from a JSON drawing, a holes drawing, a vectorized page,
# inbetweens of pare.pli and hook.pli and of a scene's column, a denoised bubb2.pli, every stock level
# re-saved by `convert X.pli -o Y.pli`) and compares what OpenToonz loads with what ToonAlgo reads:
# per frame the stroke and filled-region counts, per stroke its style and control points, per style its
# colour (compare_points.py); with SCENES=1 also the xsheet of each scene, row by row (compare_scene.py).
#
# Usage: scripts/opentoonz-check.sh [BUILD_DIR]     (default /work/otbuild; ~1 h of one core at first)
#   SCENES=1    also build and check scene loading (toonzlib & co.: 232 more sources, several hours of
#               one core at nice 19; resumable: run again and it goes on where it stopped)
#   BUILD_ONLY=1  build (and link) only, e.g. in the background: nohup env SCENES=1 BUILD_ONLY=1 scripts/opentoonz-check.sh &
#   SKIP_BUILD=1  link with the objects already compiled, build nothing
#   OT_SRC=DIR  an OpenToonz checkout (default: a shallow clone of github.com/opentoonz/opentoonz in BUILD_DIR)
#   TOONALGO=PATH  the toonalgo binary (default build/ci/bin/toonalgo; its libraries in build/ci/lib)
#   JOBS=N      parallel compiles (default 1)
# Needs (locally only, not in scripts/install-deps.sh): qtbase5-dev libqt5opengl5-dev liblz4-dev
# libglu1-mesa-dev libjpeg-dev freeglut3-dev; for SCENES=1 also qtscript5-dev qtmultimedia5-dev
# libmypaint-dev libglew-dev libsuperlu-dev.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-/work/otbuild}"
toonalgo="${TOONALGO:-$repo/build/ci/bin/toonalgo}"
talib="$(dirname "$toonalgo")/../lib"
check="$repo/tests/opentoonz_check"
mkdir -p "$build"
cd "$build"

if [ ! -d toonz/sources/common ]; then
    src="${OT_SRC:-}"
    if [ -z "$src" ]; then
        git clone --depth 1 https://github.com/opentoonz/opentoonz.git src
        src="$build/src"
    fi
    if [ -d "$src/.git" ] || git -C "$src" rev-parse --git-dir >/dev/null 2>&1; then
        git -C "$src" archive --format=tar HEAD toonz/sources/common toonz/sources/include toonz/sources/image toonz/sources/tnzcore/CMakeLists.txt \
            toonz/sources/tnzbase toonz/sources/tnzext toonz/sources/toonzlib | tar -x -C "$build"
    else
        mkdir -p toonz/sources && cp -r "$src/toonz/sources/"{common,include,image,tnzcore,tnzbase,tnzext,toonzlib} toonz/sources/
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
core_objs() {
    while read -r f; do [ -f "obj/$f.o" ] && echo "obj/$f.o"; done < core_srcs.txt
    ls obj/moc/{tundo,tthread,tthreadp,tmsgcore,tfunctorinvoker}.moc.o 2>/dev/null
}
rm -f libotcore.a && ar rcs libotcore.a $(core_objs)

libs="$(pkg-config --libs Qt5Core Qt5Gui Qt5OpenGL Qt5Network Qt5Widgets) -lglut -lGLU -lGL -llz4 -lz -ljpeg -lpthread"
flags="$(make -s -f - <<<'include Makefile
print: ; @echo $(CXXFLAGS)' print)"
# shellcheck disable=SC2086
nice -n 19 g++ $flags "$check/ot_load_pli.cpp" -o ot_load_pli \
    -Wl,--start-group libotcore.a -Wl,--end-group $libs

# Scene loading: tnzbase, tnzext and toonzlib, the sources ToonzScene::load needs first
# (order_scene_sources.py), then tnzcore's sound, which sound columns use.
if [ -n "${SCENES:-}" ]; then
    src="${OT_SRC:-$build/src}"
    if [ ! -d toonz/sources/toonzlib ]; then
        git -C "$src" archive --format=tar HEAD toonz/sources/tnzbase toonz/sources/tnzext toonz/sources/toonzlib | tar -x -C "$build"
    fi
    if [ ! -d toonz/sources/stdfx ]; then  # scenefx.cpp includes stdfx's motionawarebasefx.h: its headers only
        git -C "$src" archive --format=tar HEAD $(git -C "$src" ls-tree --name-only HEAD toonz/sources/stdfx/ | grep '\.h$') | tar -x -C "$build"
    fi
    [ -f scene_srcs.txt ] || { python3 "$check/order_scene_sources.py"; printf '%s\n' $S/common/tsound/{tsound,tsound_io,tsop}.cpp; } > scene_srcs.txt
    cat > Makefile.scene <<'MAKE'
S := toonz/sources
SRCS := $(shell cat scene_srcs.txt)
MOCH := $(S)/include/tcacheresourcepool.h $(S)/common/tfx/trendererP.h $(addprefix $(S)/include/toonz/,fullcolorpalette.h palettecontroller.h preferences.h tcolumnhandle.h tframehandle.h tfxhandle.h tobjecthandle.h tonionskinmaskhandle.h tpalettehandle.h tscenehandle.h txsheethandle.h txshlevel.h txshlevelhandle.h txshsimplelevel.h txshsoundcolumn.h stylemanager.h tcenterlinevectorizer.h movierenderer.h multimediarenderer.h scriptengine.h scriptbinding.h scriptbinding_files.h scriptbinding_image.h scriptbinding_level.h scriptbinding_scene.h scriptbinding_image_builder.h scriptbinding_renderer.h scriptbinding_rasterizer.h scriptbinding_outline_vectorizer.h scriptbinding_centerline_vectorizer.h scriptbinding_toonz_raster_converter.h)
MOCS := $(patsubst %.h,moc/%.moc.cpp,$(notdir $(MOCH)))
OBJS := $(patsubst %,obj/%.o,$(SRCS))
MOCOBJS := $(patsubst %.cpp,obj/%.o,$(MOCS))
QT := $(shell pkg-config --cflags Qt5Core Qt5Gui Qt5OpenGL Qt5Network Qt5Widgets Qt5Script Qt5Multimedia libmypaint 2>/dev/null)
INC := -I/usr/include/superlu -I$(S)/include -I$(S)/toonzlib -I$(S)/tnzbase -I$(S)/tnzext -I$(S)/common/tfx -I$(S)/common/tparam -I$(S)/common/expressions -I$(S)/common/tvectorimage -I$(S)/common/tvrender -I$(S)/common/tcore -I$(S)/image/pli -I$(S)/image -I$(S)/common/trop -I$(S)/common/tiio -I$(S)/common/flash
DEFS := -DLINUX -DTNZ_LITTLE_ENDIAN=1 -Dx64 -DQT_SHARED -DQT_GUI_LIB -DQT_CORE_LIB -DQT_NETWORK_LIB -DTNZCORE_EXPORTS -DTOONZLIB_EXPORTS -DTNZBASE_EXPORTS -DTPARAM_EXPORTS -DTXSHEET_EXPORTS -DTFX_EXPORTS -DTAPPTOOLS_EXPORTS -DTTEST_EXPORTS -DTNZEXT_EXPORTS
CXXFLAGS := -std=c++17 -O0 -g0 -fPIC -w $(DEFS) $(INC) $(QT)
all: $(OBJS) $(MOCOBJS)
moc/%.moc.cpp:
	@mkdir -p moc; /usr/lib/qt5/bin/moc $(DEFS) $(INC) $(filter %/$*.h,$(MOCH)) -o $@
obj/%.cpp.o: %.cpp
	@mkdir -p $(dir $@); $(CXX) $(CXXFLAGS) -c $< -o $@ 2> $@.err && { rm -f $@.err; echo "$$(date +%T) OK $<"; } || { echo "$$(date +%T) FAIL $<"; false; }
obj/moc/%.moc.o: moc/%.moc.cpp
	@mkdir -p obj/moc; $(CXX) $(CXXFLAGS) -c $< -o $@ 2> $@.err && { rm -f $@.err; echo "$$(date +%T) OK $<"; } || { echo "$$(date +%T) FAIL $<"; false; }
MAKE
    total=$(( $(wc -l < scene_srcs.txt) + 33 ))
    scene_objs() {
        while read -r f; do [ -f "obj/$f.o" ] && echo "obj/$f.o"; done < scene_srcs.txt
        find obj/moc -name '*.moc.o' | grep -v -E '/(tundo|tthread|tthreadp|tmsgcore|tfunctorinvoker)\.moc\.o$'
    }
    if [ -z "${SKIP_BUILD:-}" ]; then
        echo "building OpenToonz's scene loading in $build: $(scene_objs | wc -l) of $total compiled;" \
             "progress in $build/scene_make.log (nice 19, ${JOBS:-1} job(s))"
        nice -n 19 make -k -j"${JOBS:-1}" -f Makefile.scene >> scene_make.log 2>&1 || true
        grep FAIL scene_make.log | sort -u || true
    fi
    echo "scene loading: $(scene_objs | wc -l) of $total sources compiled"
    rm -f libotscene.a && ar rcs libotscene.a $(scene_objs)
    sflags="$(make -s -f Makefile.scene -f - <<<'print: ; @echo $(CXXFLAGS)' print)"
    slibs="$(pkg-config --libs Qt5Script Qt5Multimedia libmypaint glew) -lsuperlu -lblas $libs"
    # Every object of the scene library in (its classes register themselves for loading), the core as needed.
    # shellcheck disable=SC2086
    # Also tnzcore's psdlib and Qt sound and tnzbase's scanner front (outside the lists); the TWAIN/USB
    # scanner back ends are stand-ins (ot_load_tnz_stubs.cpp). Header-defined version functions appear
    # in several objects (each a shared library in OpenToonz): --allow-multiple-definition.
    mkdir -p obj/extra
    for f in common/psdlib/psd.cpp common/psdlib/psdutils.cpp common/tsound/tsound_qt.cpp tnzbase/tscanner/tscanner.cpp; do
        [ -f "obj/extra/$(basename $f).o" ] || nice -n 19 g++ $sflags -c "$S/$f" -o "obj/extra/$(basename $f).o"
    done
    if nice -n 19 g++ $sflags "$check/ot_load_tnz.cpp" "$check/ot_load_tnz_stubs.cpp" -o ot_load_tnz -Wl,--allow-multiple-definition \
        -Wl,--whole-archive libotscene.a -Wl,--no-whole-archive obj/extra/*.o \
        -Wl,--start-group libotcore.a -Wl,--end-group $slibs 2> ot_load_tnz.link.log; then
        echo "ot_load_tnz linked"
    else
        rm -f ot_load_tnz
        echo "ot_load_tnz does not link yet: $(grep -o "undefined reference to \`[^']*'" ot_load_tnz.link.log | sort -u | wc -l)" \
             "symbols undefined (in $build/ot_load_tnz.link.log)"
    fi
fi
[ -n "${BUILD_ONLY:-}" ] && exit 0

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
# A lettered drawing: ant's drawing 7 again as 0004a, held for rows 4-6 as OpenToonz writes it (one
# cell per row, TXshLevelColumn::saveData); the inbetweens must go towards it and keep the letter.
rm -rf "$out/lettered" && mkdir -p "$out/lettered"
"$toonalgo" convert "$out/scene/ant.pli" -o "$out/lettered/" >/dev/null
cp "$out/lettered/ant_0007.json" "$out/lettered/ant_0004a.json"
"$toonalgo" convert "$out/lettered/" -o "$out/scene/antl.pli" >/dev/null
python3 - "$out/scene/ant_holds.tnz" "$out/scene/lettered.tnz" <<'PY'
import sys
s = open(sys.argv[1]).read()
one = "          <cell>\n            3 3 <level id='1'/>0004 0 \n          </cell>\n"
three = "".join(f"          <cell>\n            {r} 1 <level id='1'/>0004a 0 \n          </cell>\n" for r in (3, 4, 5))
assert one in s
open(sys.argv[2], "w").write(s.replace(one, three).replace("$scenefolder/ant.pli", "$scenefolder/antl.pli"))
PY
"$toonalgo" inbetween "$out/scene/lettered.tnz" --column 1 -o "$out/scene/lettered_ib.tnz" >/dev/null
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

# Stroke by stroke: OpenToonz's reading (ot_load_pli --points) against ToonAlgo's (ta_dump_pli) of the
# same file — styles, control points, filled regions' styles, style colours, to 1e-9 — for ToonAlgo's
# outputs and every stock level.
# shellcheck disable=SC2046
nice -n 19 g++ -std=c++17 -O1 $(pkg-config --cflags eigen3) -I"$repo/libtoonalgo/include" -I"$repo/opentoonz_plugin/include" \
    "$check/ta_dump_pli.cpp" -o ta_dump_pli "$talib/libtoonalgo_opentoonz.a" "$talib/libtoonalgo.a" -lpugixml
echo
echo "stroke by stroke, OpenToonz's reading against ToonAlgo's:"
for l in "${levels[@]}"; do
    ./ot_load_pli --points "$l" > "$out/ot.json" 2>/dev/null || true
    ./ta_dump_pli "$l" > "$out/ta.json" 2>/dev/null || true
    python3 "$check/compare_points.py" "$(basename "$l")" "$out/ot.json" "$out/ta.json" || true
done
same=0 total=0
while IFS= read -r -d '' l; do
    ./ot_load_pli --points "$l" > "$out/ot.json" 2>/dev/null || true
    ./ta_dump_pli "$l" > "$out/ta.json" 2>/dev/null || true
    total=$((total + 1))
    if python3 "$check/compare_points.py" "$(basename "$(dirname "$l")")/$(basename "$l")" "$out/ot.json" "$out/ta.json" > "$out/cmp.txt"; then
        same=$((same + 1))
    else
        cat "$out/cmp.txt"
    fi
done < <(find "$lib" -name '*.pli' -print0 | sort -z)
echo "stock levels both readers read the same: $same of $total"

# Every stock level re-saved by ToonAlgo, judged by OpenToonz: its reading of the copy against its
# reading of the original — control points within half the format's step (1/16384 unit), thickness
# within 1/255 of the stroke's largest, the same styles and colours.
echo
echo "stock levels through 'toonalgo convert X.pli -o Y.pli', OpenToonz's reading of Y against X:"
mkdir -p "$out/resaved"
same=0 total=0
while IFS= read -r -d '' l; do
    y="$out/resaved/$(basename "$(dirname "$l")")_$(basename "$l")"
    "$toonalgo" convert "$l" -o "$y" >/dev/null 2>&1 || { echo "$(basename "$l"): convert FAILED"; continue; }
    ./ot_load_pli --points "$l" > "$out/ot.json" 2>/dev/null || true
    ./ot_load_pli --points "$y" > "$out/ot_y.json" 2>/dev/null || true
    total=$((total + 1))
    if python3 "$check/compare_points.py" "$(basename "$y")" "$out/ot.json" "$out/ot_y.json" --coords 3.1e-5 --thick 0.00393 > "$out/cmp.txt"; then
        same=$((same + 1))
    else
        cat "$out/cmp.txt"
    fi
done < <(find "$lib" -name '*.pli' -print0 | sort -z)
echo "stock levels OpenToonz reads back the same: $same of $total"

# Scenes: OpenToonz's xsheet against ToonAlgo's reading of the same .tnz.
if [ -x ot_load_tnz ]; then
    echo
    echo "scenes, OpenToonz's ToonzScene::load against 'toonalgo info SCENE.tnz --json':"
    rm -rf "$out/stuff" && mkdir -p "$out/stuff"
    for t in "$out"/scene/*.tnz; do
        ./ot_load_tnz "$(cd "$out/stuff" && pwd)" "$(cd "$(dirname "$t")" && pwd)/$(basename "$t")" > "$out/ot_scene.json" 2>/dev/null || true
        "$toonalgo" info "$t" --json > "$out/ta_scene.json"
        python3 "$check/compare_scene.py" "$(basename "$t")" "$out/ot_scene.json" "$out/ta_scene.json" || true
    done
fi
