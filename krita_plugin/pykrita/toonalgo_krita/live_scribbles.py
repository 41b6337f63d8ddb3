"""Live Smart Scribbles without Krita: the sketch's precompute (segments, smoothness graph) is built once
in a toonalgo.Scribbler; each update adds the scribbles that are new and removes the ones that are gone
(matched by their points, colour and label), then re-solves only the cuts. Tested by
krita_plugin/tests/test_interactive.py; the Krita side polls the scribble layer (interactive.py)."""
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
        return logic.label_layers(labelled, labels, scribbles, self.width, self.height, self.dpi)
