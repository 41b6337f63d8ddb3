"""Live Smart Scribbles without Krita: the sketch's precompute (segments, smoothness graph) is built once
in a toonalgo.Scribbler; each update adds the scribbles that are new and removes the ones that are gone
(matched by their points, colour and label), then re-solves only the cuts. Tested by
krita_plugin/tests/test_interactive.py; the Krita side polls the scribble layer (interactive.py)."""
import time
from typing import Dict, FrozenSet, Optional, Tuple

import toonalgo

try:
    from . import logic
except ImportError:  # imported on its own (the tests put this folder on sys.path)
    import logic

# A live label layer's shapes are named PART_PREFIX0, PART_PREFIX1, … (one per width class): the host
# replaces only these, so a shape the artist added to a label layer stays.
PART_PREFIX = "toonalgo-part-"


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
        # What each label layer holds as the host last drew it: label → (stroke indices, colour).
        self.members: Dict[str, Tuple[FrozenSet[int], str]] = {}
        self.last_solve_ms = 0.0  # CPU time of the last update's solve (process time)

    def update(self, scribbles: "toonalgo.Graph") -> Optional[logic.SegmentResult]:
        """The label layers for `scribbles`, or None when they are the ones of the last update.

        Each layer's `svg` draws its strokes as few shapes (one path per width class, every stroke a
        subpath, named PART_PREFIX + n): Krita 5.1.5 adds or removes a shape at a fixed cost each (a
        command stroke and a wait for the image), so one shape per stroke made a dense sketch's update
        cost hundreds of those. `changed` says whether a layer's strokes or colour differ from the last
        update's (only those need new shapes); `result.gone` lists the labels with no layer any more."""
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
            result = logic.SegmentResult()
            result.gone, self.members = list(self.members), {}
            return result
        start = time.process_time()
        labelled, labels = self.solver.solve()
        self.last_solve_ms = 1000.0 * (time.process_time() - start)
        return self._layers(labelled, labels, scribbles)

    def forget_layers(self) -> None:
        """The label layers are gone (deleted by the artist): the next update describes all of them as changed."""
        self.members = {}

    def _layers(self, labelled: "toonalgo.Graph", labels, scribbles: "toonalgo.Graph") -> logic.SegmentResult:
        colours: Dict[str, str] = {}
        for s in scribbles.strokes:
            colours.setdefault(s.label or s.color, s.color or "#000000")
        by_label: Dict[str, list] = {}
        for i, label in enumerate(labelled.labels):  # labels only: the strokes stay in the module
            by_label.setdefault(label, []).append(i)
        result = logic.SegmentResult()
        members = {}
        for label, name in zip(labels, toonalgo.readable_labels(labels)):
            indices, colour = by_label.get(label, []), colours.get(label, "#000000")
            members[label] = (frozenset(indices), colour)
            layer = logic.LabelLayer(label, colour, labelled.to_krita_label_svg(indices, colour, self.width, self.height, self.dpi, PART_PREFIX),
                                     len(indices), name=name)
            layer.changed = self.members.get(label) != members[label]
            result.layers.append(layer)
        result.unlabelled = len(by_label.get("", []))
        result.gone = [label for label in self.members if label not in members]
        self.members = members
        return result
