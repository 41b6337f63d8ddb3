#!/usr/bin/env bash
# Installs the ToonAlgo plugin for the current user's Krita 5 (or removes it with --uninstall):
#   ~/.local/share/krita/pykrita/toonalgo_krita/   the plugin and the toonalgo module (.so)
#   ~/.local/share/krita/pykrita/toonalgo_krita.desktop
#   ~/.local/share/krita/actions/toonalgo_krita.action
#   ~/.config/kritarc                              [python] enable_toonalgo_krita=true
# Usage: krita_plugin/install.sh [--uninstall] [--module PATH/toonalgo.cpython-311-x86_64-linux-gnu.so]
# (the module defaults to the one in build/release/python or build/dev/python).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
data="${XDG_DATA_HOME:-$HOME/.local/share}/krita"
config="${XDG_CONFIG_HOME:-$HOME/.config}"
uninstall=0
module=""
while [ $# -gt 0 ]; do
    case "$1" in
        --uninstall) uninstall=1 ;;
        --module) module="$2"; shift ;;
        *) echo "error: unknown option $1" >&2; exit 2 ;;
    esac
    shift
done
kritarc="$config/kritarc"
set_enabled() {  # Krita writes keys outside any section: edit the file as text, not as INI
    local value="$1"
    mkdir -p "$config"
    touch "$kritarc"
    local tmp
    tmp="$(mktemp "$kritarc.XXXXXX")"
    awk -v v="$value" '
        /^\[/ { if (in_py && !done) { print "enable_toonalgo_krita=" v; done = 1 } in_py = ($0 == "[python]") }
        in_py && /^enable_toonalgo_krita=/ { if (!done) { print "enable_toonalgo_krita=" v; done = 1 } next }
        { print }
        END { if (!done) { if (!in_py) print "[python]"; print "enable_toonalgo_krita=" v } }
    ' "$kritarc" > "$tmp"
    mv "$tmp" "$kritarc"
}
if [ "$uninstall" = 1 ]; then
    rm -rf "$data/pykrita/toonalgo_krita" "$data/pykrita/toonalgo_krita.desktop" "$data/actions/toonalgo_krita.action"
    [ -f "$kritarc" ] && set_enabled false
    echo "ToonAlgo plugin removed from $data"
    exit 0
fi
if [ -z "$module" ]; then
    for b in "$here/../build/release/python" "$here/../build/dev/python" "$here/../build/ci/python"; do
        m=$(ls "$b"/toonalgo.cpython-*.so 2>/dev/null | head -n 1 || true)
        if [ -n "$m" ]; then module="$m"; break; fi
    done
fi
[ -n "$module" ] && [ -f "$module" ] || { echo "error: no toonalgo module built (cmake --build --preset release), or pass --module PATH" >&2; exit 1; }
mkdir -p "$data/pykrita/toonalgo_krita" "$data/actions"
cp "$here"/pykrita/toonalgo_krita/*.py "$data/pykrita/toonalgo_krita/"
cp "$module" "$data/pykrita/toonalgo_krita/"
# OpenCV's codecs for images other than PNG, loaded on demand from beside the module.
codecs="$(dirname "$module")/../lib/toonalgo/libtoonalgo_opencv_codecs.so"
[ -f "$codecs" ] && cp "$codecs" "$data/pykrita/toonalgo_krita/"
cp "$here/pykrita/toonalgo_krita.desktop" "$data/pykrita/"
cp "$here/pykrita/toonalgo_krita.action" "$data/actions/"
set_enabled true
echo "ToonAlgo plugin installed into $data (restart Krita; Settings > Dockers > ToonAlgo)"
