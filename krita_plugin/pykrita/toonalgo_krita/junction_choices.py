"""Junction choices for Vectorize (seed Fig. 4.20, by guide strokes), without Krita: the markers layer's
SVG, the guides read back from that layer's shapes, and the re-configured centerlines. The work is the
toonalgo module's (Vectorization.apply_guide); tested by krita_plugin/tests/test_interactive.py."""
import re
from typing import List, Sequence, Tuple

import toonalgo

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


class JunctionSession:
    """One vectorized layer whose junctions guides re-configure."""

    def __init__(self, vectorization: "toonalgo.Vectorization", width: int, height: int, dpi: float):
        self.vectorization, self.width, self.height, self.dpi = vectorization, width, height, dpi
        self.history = []  # every guide's result, in order

    @classmethod
    def from_pixels(cls, bgra: bytes, width: int, height: int, dpi: float, progress=None) -> "JunctionSession":
        return cls(toonalgo.vectorize_editable(bgra, width, height, progress=progress), width, height, dpi)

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
        return results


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
