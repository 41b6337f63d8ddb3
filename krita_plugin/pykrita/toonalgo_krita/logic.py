"""The plugin's work, without Krita: layer data in (SVG text, BGRA bytes), layer data out.

Everything here runs on the `toonalgo` module (the C++ core); no algorithm is written in Python. The
Krita side (docker.py) only reads layers, shows progress and creates the result layers, so this file
is tested with the module alone (krita_plugin/tests/test_logic.py).
"""
import re
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional

import toonalgo

Progress = Optional[Callable[[float, str], Optional[bool]]]


@dataclass
class LabelLayer:
    label: str       # the scribbles' colour ("#rrggbb") or label
    color: str       # the colour the strokes get
    svg: str         # shapes for VectorLayer.addShapesFromSvg (points)
    strokes: int
    mask: Optional[bytes] = None  # BGRA area fill (LazyBrush) or None
    name: str = ""   # the layer name: the label, or a colour's common name ("red" for "#e6194b")


@dataclass
class SegmentResult:
    layers: List[LabelLayer] = field(default_factory=list)
    unlabelled: int = 0


def to_bgra8(data: bytes, depth: str) -> bytes:
    """Krita's pixel bytes of an RGBA layer ("U8" or "U16", little-endian channels) as 8-bit BGRA:
    16-bit channels keep their high byte."""
    if depth == "U8":
        return bytes(data)
    if depth == "U16":
        return bytes(data)[1::2]
    raise ValueError("%s layers are not supported: only 8- and 16-bit RGBA" % depth)


def from_bgra8(bgra: bytes, depth: str) -> bytes:
    """8-bit BGRA as Krita's pixel bytes of that depth: a 16-bit channel repeats the byte (b · 257)."""
    if depth == "U8":
        return bgra
    if depth == "U16":
        out = bytearray(2 * len(bgra))
        out[0::2] = bgra
        out[1::2] = bgra
        return bytes(out)
    raise ValueError("%s layers are not supported: only 8- and 16-bit RGBA" % depth)


def scribbles_from_pixels(bgra: bytes, width: int, height: int, min_pixels: int = 12) -> "toonalgo.Graph":
    """Scribbles painted on a paint layer: each painted colour is a label. The pixels of a colour are
    vectorized into centerlines (the core's vectorization), which become that colour's scribbles."""
    if len(bgra) != width * height * 4:
        raise ValueError("scribble pixels: expected %d bytes, got %d" % (width * height * 4, len(bgra)))
    scribbles = toonalgo.Graph(width, height)
    for color, art in toonalgo.colour_layers(bgra, width, height, min_pixels):
        for s in toonalgo.vectorize(art, width, height, base=True).strokes:
            if len(s.points) >= 2:
                scribbles.add_stroke(s.points, max(1.0, sum(s.width) / len(s.width)), color)
    return scribbles


# Names Krita (or our own writer) gives shapes by itself: not names an artist chose for a part.
_GENERATED_NAME = re.compile(r"^(shape|path|ellipse|rect|circle|line|polyline|polygon|group)?[-_ ]?\d*$", re.IGNORECASE)


def given_name(name: str) -> str:
    """A layer's or shape's name as a label, or "" when it is one Krita made up ("shape3", "path12")."""
    name = (name or "").strip()
    return "" if _GENERATED_NAME.match(name) else name


def named_scribbles(parts, width: int, height: int) -> "toonalgo.Graph":
    """Scribbles from named parts [(name, scribble graph)] — a scribble group's child layers, or a vector
    layer's shapes: every stroke of a part takes the part's name as its label when the name is one the
    artist gave (else it keeps its colour, whose common name then names the layer)."""
    out = toonalgo.Graph(width, height)
    for name, graph in parts:
        label = given_name(name)
        for s in graph.strokes:
            if len(s.points) >= 2:
                out.add_stroke(s.points, max(1.0, sum(s.width) / len(s.width)), s.color or "#000000", label or s.label, s.closed)
    return out


def smart_scribbles(sketch_svg: str, scribbles: "toonalgo.Graph", width: int, height: int, dpi: float,
                    locality: str = "global", masks: bool = False, progress: Progress = None) -> SegmentResult:
    """Smart Scribbles on a vector layer: one LabelLayer per label (strokes in the label's colour),
    with an area mask each when `masks`. Strokes no scribble claims stay unlabelled (the background)."""
    drawing = toonalgo.Graph.from_svg(sketch_svg, dpi)
    drawing.width, drawing.height = width, height
    if len(drawing) == 0:
        raise ValueError("the sketch layer has no strokes")
    if len(scribbles) == 0:
        raise ValueError("the scribble layer has no scribbles")
    labelled, labels = toonalgo.segment(drawing, scribbles, locality, False, progress)
    return label_layers(labelled, labels, scribbles, width, height, dpi, masks)


def label_layers(labelled: "toonalgo.Graph", labels: List[str], scribbles: "toonalgo.Graph", width: int, height: int, dpi: float,
                 masks: bool = False) -> SegmentResult:
    """A labelled drawing as one LabelLayer per label, named after the label (a scribble layer's or
    shape's name) or the colour's common name."""
    colours = {}
    for s in scribbles.strokes:
        colours.setdefault(s.label or s.color, s.color or "#000000")
    out = SegmentResult()
    names = toonalgo.readable_labels(labels)
    strokes = labelled.strokes  # one copy out of the module, grouped by label in one pass
    by_label = {}
    for s in strokes:
        by_label.setdefault(s.label, []).append(s)
    for label, name in zip(labels, names):
        part = toonalgo.Graph(width, height)
        for s in by_label.get(label, []):
            part.add_stroke(s.points, sum(s.width) / len(s.width), colours.get(label, "#000000"), label, s.closed)
        layer = LabelLayer(label, colours.get(label, "#000000"), part.to_krita_svg(width, height, dpi), len(part), name=name)
        if masks:
            alpha = toonalgo.area_mask(labelled, label, width, height)
            c = colours.get(label, "#000000").lstrip("#")
            r, g, b = int(c[0:2], 16), int(c[2:4], 16), int(c[4:6], 16)
            pixels = bytearray(width * height * 4)
            for i, a in enumerate(alpha):
                if a:
                    pixels[4 * i:4 * i + 4] = bytes((b, g, r, a))
            layer.mask = bytes(pixels)
        out.layers.append(layer)
    out.unlabelled = len(by_label.get("", []))
    return out


def vectorize_pixels(bgra: bytes, width: int, height: int, dpi: float, base: bool = False,
                     progress: Progress = None):
    """Line art of a paint layer → (shapes SVG for a new vector layer, stroke count)."""
    graph = toonalgo.vectorize(bgra, width, height, base=base, progress=progress)
    return graph.to_krita_svg(width, height, dpi), len(graph)


def inbetween_keys(keys: Dict[int, bytes], width: int, height: int, progress: Progress = None,
                   texture: bool = True) -> Dict[int, bytes]:
    """An animated paint layer's keyframes (time → BGRA) → BGRA frames for every time strictly between
    consecutive keys: each key vectorized, BetweenIT inbetweens drawn with the keys' own pixels
    (texture=True: splats carried along the strokes, cross-faded) or as plain lines."""
    times = sorted(keys)
    if len(times) < 2:
        raise ValueError("inbetweening needs at least two keyframes")
    graphs = {}
    for n, t in enumerate(times):
        if progress and progress(0.5 * n / len(times), "vectorizing keys") is False:
            raise toonalgo.Cancelled("cancelled by the user")
        graphs[t] = toonalgo.vectorize(keys[t], width, height)
    frames = {}
    for n, (a, b) in enumerate(zip(times, times[1:])):
        if progress and progress(0.5 + 0.5 * n / (len(times) - 1), "inbetweening") is False:
            raise toonalgo.Cancelled("cancelled by the user")
        if texture:
            made = toonalgo.inbetween_textured(keys[a], keys[b], width, height, graphs[a], graphs[b], b - a - 1)
            for k, f in enumerate(made):
                frames[a + 1 + k] = f
            continue
        for k, g in enumerate(toonalgo.inbetween(graphs[a], graphs[b], b - a - 1)):
            frames[a + 1 + k] = g.render(width, height)
    return frames


def denoise_frames(frames: Dict[int, bytes], width: int, height: int, level: float = 1.0,
                   progress: Progress = None, texture: bool = True) -> Dict[int, bytes]:
    """Sketchy frames (time → BGRA) → the same times with their temporal noise reduced to `level`, each
    drawn with its own pixels carried along its denoised strokes (texture=True) or as plain lines."""
    times = sorted(frames)
    if len(times) < 2:
        raise ValueError("temporal noise control needs at least two frames")
    graphs = [toonalgo.vectorize(frames[t], width, height, base=True) for t in times]
    if texture:
        made = toonalgo.denoise_textured([frames[t] for t in times], width, height, graphs, level, 7, progress)
        return dict(zip(times, made))
    clean = toonalgo.denoise(graphs, level, 7, progress)
    return {t: g.render(width, height) for t, g in zip(times, clean)}
