"""Live Smart Scribbles without Krita: the sketch's precompute (segments, smoothness graph) is built once
in a toonalgo.Scribbler; each update adds the scribbles that are new and removes the ones that are gone
(matched by their points, colour and label), then re-solves only the cuts. Tested by
krita_plugin/tests/test_interactive.py; the Krita side polls the scribble layer (interactive.py)."""
import re
import time
from typing import Dict, Optional, Tuple

import toonalgo

try:
    from . import logic
except ImportError:  # imported on its own (the tests put this folder on sys.path)
    import logic


def _key(stroke) -> Tuple:
    return (tuple((round(x, 2), round(y, 2)) for x, y in stroke.points), stroke.color, stroke.label, stroke.closed)


class LiveSegmentation:
    def __init__(self, sketch_svg: str, width: int, height: int, dpi: float, locality: str = "global"):
        drawing = toonalgo.Graph.from_svg(sketch_svg, dpi)
        drawing.width, drawing.height = width, height
        if len(drawing) == 0:
            raise ValueError("the sketch layer has no strokes")
        self.width, self.height, self.dpi, self.locality = width, height, dpi, locality
        self.solver = toonalgo.Scribbler(drawing)
        self.handles: Dict[Tuple, int] = {}
        self.last_solve_ms = 0.0  # CPU time of the last update's solve (process time)

    def update(self, scribbles: "toonalgo.Graph") -> Optional[logic.SegmentResult]:
        """The label layers for `scribbles`, or None when they are the ones of the last update."""
        strokes = {_key(s): s for s in scribbles.strokes}
        gone = [k for k in self.handles if k not in strokes]
        new = [k for k in strokes if k not in self.handles]
        if not gone and not new:
            return None
        for k in gone:
            self.solver.remove_scribble(self.handles.pop(k))
        for k in new:
            self.handles[k] = self.solver.add_scribble(strokes[k], self.locality)
        if not self.handles:
            return logic.SegmentResult()
        start = time.process_time()
        labelled, labels = self.solver.solve()
        self.last_solve_ms = 1000.0 * (time.process_time() - start)
        result = logic.label_layers(labelled, labels, scribbles, self.width, self.height, self.dpi)
        self._changes(result, labelled)
        return result

    def forget_layers(self) -> None:
        """The label layers are gone (deleted by the artist): the next update describes all of them anew."""
        self.members = {}

    def _changes(self, result: logic.SegmentResult, labelled: "toonalgo.Graph") -> None:
        """What each label layer must change since the last update, so a host moves only the strokes whose
        label changed instead of rebuilding every layer (on a dense sketch most strokes keep their label):
        per layer `added_svg` (the strokes that joined it, each shape named SHAPE_PREFIX + stroke id) and
        `removed` (the shape names that left it); `result.gone`, the labels with no layer any more."""
        members = getattr(self, "members", {})
        colours = {layer.label: layer.color for layer in result.layers}
        by_label: Dict[str, Dict[str, object]] = {}
        for st in labelled.strokes:
            if st.label:
                by_label.setdefault(st.label, {})[SHAPE_PREFIX + str(st.id)] = st
        for layer in result.layers:
            now, before = by_label.get(layer.label, {}), members.get(layer.label, {})
            joined = [name for name in now if name not in before]
            layer.removed = [name for name in before if name not in now]
            part = toonalgo.Graph(self.width, self.height)
            for name in joined:
                st = now[name]
                part.add_stroke(st.points, sum(st.width) / len(st.width), colours[layer.label], layer.label, st.closed)
            layer.added = len(joined)
            layer.added_svg = name_shapes(part.to_krita_svg(self.width, self.height, self.dpi), joined) if joined else ""
        result.gone = [label for label in members if label not in by_label]
        self.members = {label: dict.fromkeys(names) for label, names in by_label.items()}


SHAPE_PREFIX = "toonalgo-s"  # a label layer's shape names: the sketch stroke's id after it
_SHAPE_ID = re.compile(r'id="shape(\d+)"')


def name_shapes(svg: str, names) -> str:
    """The core's SVG with its shapes' ids (shape0, shape1, … in stroke order) replaced by `names`:
    Krita keeps an id as the shape's name."""
    return _SHAPE_ID.sub(lambda m: 'id="%s"' % names[int(m.group(1))], svg)
