"""Junction choices for Vectorize (seed Fig. 4.20, by guide strokes), without Krita: the markers layer's
SVG, the guides read back from that layer's shapes, and the re-configured centerlines. The work is the
toonalgo module's (Vectorization.apply_guide); tested by krita_plugin/tests/test_interactive.py.

The guides applied are kept beside the document (DOC.kra.⟨layer⟩.toonalgo-junctions.json, written
atomically as the inbetween edits file is) with a fingerprint of the line art they were drawn on; when
the same line art is vectorized again (after a reload) they are replayed, so the choices come back."""
import hashlib
import json
import os
import re
from typing import List, Sequence, Tuple

import toonalgo

try:
    from .edit_session import sidecar_path, write_atomically
except ImportError:  # imported on its own (the tests put this folder on sys.path)
    from edit_session import sidecar_path, write_atomically

MARKER_PREFIX = "toonalgo-junction"  # marker shapes' ids (Krita keeps them as the shapes' names)
AUTO_COLOUR, EDITED_COLOUR, ENTRY_COLOUR = "#ff8c00", "#000000", "#ffd700"  # Fig. 4.20: yellow entry dots, choices in black

_ELEMENT = re.compile(r"<(path|line|polyline|polygon|rect|circle|ellipse)\b")


def is_marker(shape_name: str) -> bool:
    return shape_name.startswith(MARKER_PREFIX)


def shape_document(element_svg: str, width: int, height: int, dpi: float) -> str:
    """One shape's SVG (Shape.toSvg(), points, its transform included) as a document the core reads."""
    w, h = width * 72.0 / dpi, height * 72.0 / dpi
    return ('<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g">%s</svg>'
            % (w, h, w, h, element_svg))


def markers_svg(junctions: Sequence[dict], width: int, height: int, dpi: float) -> str:
    """A circle per ambiguous junction (orange: Algorithm 1's choice, black: chosen by a guide) and a
    yellow dot per entry point, as shapes for VectorLayer.addShapesFromSvg (points)."""
    k = 72.0 / dpi
    parts = []
    for j in junctions:
        cx, cy = j["centre"]
        r = max(j["radius"], 2.0) + 3.0
        colour = EDITED_COLOUR if j["edited"] else AUTO_COLOUR
        parts.append('<circle id="%s-%d" cx="%.3f" cy="%.3f" r="%.3f" fill="none" stroke="%s" stroke-width="%.3f"/>'
                     % (MARKER_PREFIX, j["index"], cx * k, cy * k, r * k, colour, 1.5 * k))
        for e, entry in enumerate(j["entries"]):
            ex, ey = entry["point"]
            parts.append('<circle id="%s-%d-entry-%d" cx="%.3f" cy="%.3f" r="%.3f" fill="%s" stroke="none"/>'
                         % (MARKER_PREFIX, j["index"], e, ex * k, ey * k, 2.0 * k, ENTRY_COLOUR))
    w, h = width * k, height * k
    return ('<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g">%s</svg>'
            % (w, h, w, h, "".join(parts)))


def guides_from_shapes(shapes: Sequence[Tuple[str, str]], width: int, height: int, dpi: float) -> List[List[Tuple[float, float]]]:
    """The guide strokes among a markers layer's shapes [(name, Shape.toSvg())], in drawing order (px):
    every shape that is not one of our markers."""
    guides = []
    for name, svg in shapes:
        if is_marker(name) or not _ELEMENT.search(svg):
            continue
        g = toonalgo.Graph.from_svg(shape_document(svg, width, height, dpi), dpi)
        guides.extend(s.points for s in g.strokes if len(s.points) >= 2)
    return guides


JUNCTIONS_FORMAT = "toonalgo-junctions"


def junctions_path(document_path: str, layer: str) -> str:
    """Where a document's junction choices for a line-art layer live: DOC.kra.⟨layer⟩.toonalgo-junctions.json
    (the layer name made file-safe, as the inbetween edits file's)."""
    return sidecar_path(document_path, layer, "junctions")


def fingerprint(bgra: bytes, width: int, height: int) -> str:
    """The line art the guides were drawn on: its size and a SHA-1 of its pixels."""
    return "%dx%d:%s" % (width, height, hashlib.sha1(bgra).hexdigest())


class JunctionSession:
    """One vectorized layer whose junctions guides re-configure."""

    def __init__(self, vectorization: "toonalgo.Vectorization", width: int, height: int, dpi: float, source: str = ""):
        self.vectorization, self.width, self.height, self.dpi = vectorization, width, height, dpi
        self.source = source  # fingerprint() of the line art
        self.history = []  # every guide's result, in order
        self.guides = []  # every guide applied, in order ([[x, y], …] px): what the choices file keeps

    @classmethod
    def from_pixels(cls, bgra: bytes, width: int, height: int, dpi: float, progress=None) -> "JunctionSession":
        return cls(toonalgo.vectorize_editable(bgra, width, height, progress=progress), width, height, dpi,
                   fingerprint(bgra, width, height))

    def junctions(self):
        return self.vectorization.junctions()

    def stroke_count(self) -> int:
        return len(self.vectorization.graph)

    def centerlines_svg(self) -> str:
        return self.vectorization.graph.to_krita_svg(self.width, self.height, self.dpi)

    def markers_svg(self) -> str:
        return markers_svg(self.junctions(), self.width, self.height, self.dpi)

    def apply(self, guides: Sequence[Sequence[Tuple[float, float]]]) -> List[dict]:
        """Applies guides in order; returns each one's result ({choices, reason})."""
        results = [self.vectorization.apply_guide(list(g)) for g in guides]
        self.history.extend(results)
        self.guides.extend([[float(x), float(y)] for x, y in g] for g in guides)
        return results

    # The choices file ------------------------------------------------------------------------------
    def document(self) -> dict:
        return {"format": JUNCTIONS_FORMAT, "version": 1, "source": self.source, "guides": self.guides}

    def save(self, path: str) -> None:
        write_atomically(path, json.dumps(self.document(), indent=1) + "\n")

    def restore(self, path: str) -> int:
        """The guides saved at `path` applied again when they were drawn on this line art: how many (0
        when there is no file, or it belongs to other pixels). A damaged file raises ValueError."""
        if not os.path.exists(path):
            return 0
        try:
            with open(path, encoding="utf-8") as f:
                saved = json.load(f)
        except (OSError, ValueError) as e:
            raise ValueError("cannot read the junction choices %s: %s" % (path, e))
        if not isinstance(saved, dict) or saved.get("format") != JUNCTIONS_FORMAT:
            raise ValueError("%s is not a %s file" % (path, JUNCTIONS_FORMAT))
        if saved.get("source") != self.source:
            return 0  # the line art changed since: its old choices do not apply
        guides = [[(float(x), float(y)) for x, y in g] for g in saved.get("guides", []) if len(g) >= 2]
        self.apply(guides)
        return len(guides)


def describe(results: Sequence[dict]) -> str:
    """A status line for the docker: what the guides chose, or why not."""
    chosen = [c for r in results for c in r["choices"]]
    if not chosen:
        reasons = sorted({r["reason"] for r in results if r["reason"]})
        return "Junction guides: nothing chosen (%s)." % ("; ".join(reasons) or "no guide drawn")
    words = []
    for c in chosen:
        if c["to"] < 0:
            words.append("junction %d: entry %d ends there" % (c["junction"], c["from"]))
        else:
            words.append("junction %d: entry %d continues into %d%s" % (c["junction"], c["from"], c["to"], " (sharp)" if c["sharp"] else ""))
    return "Junction guides: " + "; ".join(words) + "."
