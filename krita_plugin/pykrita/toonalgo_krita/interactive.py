"""The docker's interactive tools in Krita (issue 20): junction choices after Vectorize, and live Smart
Scribbles. Both watch a layer with a QTimer (Krita 5.1's Python API has no shape-added signal) and act
when its content changed: a guide drawn on the junctions layer re-configures the junctions it runs
through; a scribble drawn (or erased) on the scribble layer re-solves the labels."""
import time

from krita import Krita
from PyQt5.QtCore import QTimer
from PyQt5.QtWidgets import QCheckBox, QHBoxLayout, QPushButton, QWidget

import toonalgo

from . import host
from .junction_choices import describe, guides_from_shapes, is_marker, junctions_path
from .live_scribbles import LiveSegmentation, name_shapes

POLL_MS = 250  # how often a watched layer is read (a change shows within this plus the update)
# Krita 5.1.5 takes about 3× as long to remove a shape (Shape.remove) as to add one in addShapesFromSvg
# (dense test: 3–5 ms against 1.2 ms at load 15), so a label layer losing over a quarter of its shapes is made again.
REMOVE_COST = 3.0
SKETCH_EVERY = 8  # live scribbles: the sketch layer (large, rarely edited) is read every 8th poll, 2 s


def _elapsed(start):
    wall, cpu = start
    return 1000.0 * (time.perf_counter() - wall), 1000.0 * (time.process_time() - cpu)


def _now():
    return time.perf_counter(), time.process_time()


class JunctionEditor:
    """After Vectorize: "⟨layer⟩ junctions", a temporary vector layer of markers (a circle per ambiguous
    junction, orange when Algorithm 1 chose, black once a guide did; a yellow dot per entry, Fig. 4.20).
    A stroke drawn on it is a guide: it is applied as soon as it appears (or with Apply junction guides),
    the centerlines are rebuilt and the markers redrawn without the guide."""

    def __init__(self, docker, form):
        self.docker, self.session, self.layer = docker, None, None
        self.timings = []  # (wall ms, CPU ms) per applied guide: guide → updated centerlines
        row = QWidget()
        box = QHBoxLayout(row)
        box.setContentsMargins(0, 0, 0, 0)
        self.apply_button = QPushButton("Apply junction guides")
        self.apply_button.clicked.connect(self.apply)
        self.done_button = QPushButton("Done")
        self.done_button.setToolTip("Remove the junction markers layer")
        self.done_button.clicked.connect(self.finish)
        box.addWidget(self.apply_button)
        box.addWidget(self.done_button)
        form.addRow(row)
        self.timer = QTimer(docker)
        self.timer.setInterval(POLL_MS)
        self.timer.timeout.connect(self._poll)
        self._enable(False)
        Krita.instance().notifier().imageSaved.connect(self._saved)

    def _saved(self, filename):
        """A document saved (perhaps under a new name): the choices of its junction sessions go beside it."""
        for session in host.sessions:
            try:
                if session.guides and session.doc.fileName() == filename:
                    session.path = junctions_path(filename, session.source_node.name())
                    session.save(session.path)
            except RuntimeError:  # that document was closed
                pass

    def _enable(self, on):
        self.apply_button.setEnabled(on)
        self.done_button.setEnabled(on)

    def show_markers(self, doc):
        """Called after Vectorize: the markers layer above the new centerlines (none without junctions)."""
        self.finish()
        session = host.last_session(doc)
        if session is None or not session.junctions():
            return None
        self.session = session
        name = session.source_node.name() + " junctions"
        kept = next((n for _, n in host.all_nodes(doc) if n.name() == name and n.type() == "vectorlayer"), None)
        if kept is not None:  # saved with the document: its markers redrawn (the guides on it were applied)
            host.replace_shapes(kept, session.markers_svg())
            self.layer = kept
        else:
            self.layer = host.add_vector_layer(doc, session.layer.parentNode(), name, session.markers_svg(), session.layer)
        self._enable(True)
        self.timer.start()
        return self.layer

    def _guides(self):
        doc = self.session.doc
        shapes = [(s.name(), s.toSvg()) for s in self.layer.shapes()]
        return guides_from_shapes(shapes, doc.width(), doc.height(), doc.xRes())

    def _poll(self):
        try:
            if self.layer is not None and any(not is_marker(s.name()) for s in self.layer.shapes()):
                self.apply()
        except Exception as e:  # a timer must not raise into Krita
            self.timer.stop()
            self.docker.status.setText("Junction guides stopped: %s" % e)
            host.trace("junction guides stopped: %s" % e)

    def apply(self):
        """Applies the guides drawn on the markers layer; returns their results (None when there is no
        markers layer)."""
        if self.session is None or self.layer is None:
            self.docker.status.setText("Vectorize a layer first: its junctions get a markers layer to draw guides on.")
            return None
        start = _now()
        guides = self._guides()
        if not guides:
            self.docker.status.setText("Draw a guide stroke through a junction on '%s' first." % self.layer.name())
            return []
        results = self.session.apply(guides)
        doc = self.session.doc
        if self.session.path:  # the choices survive a save and reload (junction_choices.py)
            self.session.save(self.session.path)
        host.replace_shapes(self.session.layer, self.session.centerlines_svg())
        host.replace_shapes(self.layer, self.session.markers_svg())  # the guides go, the markers show the choice
        doc.refreshProjection()
        wall, cpu = _elapsed(start)
        self.timings.append((wall, cpu))
        self.docker.status.setText("%s (%.0f ms)" % (describe(results), wall))
        host.trace("junction guides %d -> %d strokes in %.1f ms (CPU %.1f ms)" % (len(guides), self.session.stroke_count(), wall, cpu))
        return results

    def finish(self):
        self.timer.stop()
        if self.layer is not None:
            try:
                self.layer.remove()
            except RuntimeError:  # the document was closed
                pass
            if self.session is not None:
                self.session.doc.refreshProjection()
        self.layer = None
        self._enable(False)


class LiveScribbles:
    """While "Live" is on, the scribble layer is read every POLL_MS; when it changed, the labels re-solve on
    the sketch's kept precompute (toonalgo.Scribbler) and the group "⟨sketch⟩ labels" is rebuilt."""

    def __init__(self, docker, form):
        self.docker, self.live, self.group = docker, None, None
        self.timings = []  # (wall ms, CPU ms, solve CPU ms) per update: scribble read → label layers replaced
        self.check = QCheckBox("Live (re-solve while you scribble)")
        self.check.toggled.connect(self._toggled)
        form.addRow(self.check)
        self.timer = QTimer(docker)
        self.timer.setInterval(POLL_MS)
        self.timer.timeout.connect(self.poll)

    def _toggled(self, on):
        if on:
            self.start()
        else:
            self.stop()

    def start(self):
        doc = Krita.instance().activeDocument()
        d = self.docker
        try:
            if doc is None:
                raise ValueError("open a document first")
            self.doc = doc
            self.sketch = host.find_node(doc, d.sketch.currentText())
            if self.sketch.type() != "vectorlayer":
                raise ValueError("'%s' is not a vector layer" % self.sketch.name())
            self.scribbles = host.find_node(doc, d.scribbles.currentText())
            self.live = LiveSegmentation(self.sketch.toSvg(), doc.width(), doc.height(), doc.xRes(), "local" if d.local.isChecked() else "global")
        except (ValueError, toonalgo.Error) as e:
            d.status.setText("Live Smart Scribbles: %s." % e)
            host.trace("live scribbles: %s" % e)
            self.check.setChecked(False)
            return
        self.signature, self.group, self.layers, self.last_look_ms, self.polls = None, None, {}, 0.0, 0
        self.timer.start()
        self.poll()

    def stop(self):
        self.timer.stop()
        self.live = None

    def _signature(self, node):
        if node.type() == "vectorlayer":
            return node.toSvg()
        if node.type() == "grouplayer":
            return tuple(self._signature(c) for c in node.childNodes())
        if node.type() == "paintlayer":
            return hash(bytes(node.pixelData(0, 0, self.doc.width(), self.doc.height())))
        return None

    def poll(self):
        """One look at the scribble layer; returns True when the labels were updated."""
        if self.live is None:
            return False
        try:
            start = _now()
            self.polls += 1
            if self.signature is None or self.polls % SKETCH_EVERY == 0:  # the sketch changes rarely: looked at less often
                self.sketch_svg = self.sketch.toSvg()
            sketch_svg = self.sketch_svg
            signature = (sketch_svg, self._signature(self.scribbles))
            self.last_look_ms = _elapsed(start)[0]  # what a poll costs when nothing changed
            if signature == self.signature:
                return False
            if self.signature is not None and sketch_svg != self.signature[0]:  # the sketch itself was edited: a new precompute
                self.live = LiveSegmentation(sketch_svg, self.doc.width(), self.doc.height(), self.doc.xRes(), self.live.locality)
            self.signature = signature
            scribbles = host.scribbles_of(self.doc, self.scribbles)
            read = _elapsed(start)[0]
            result = self.live.update(scribbles)
            if result is None:
                return False
            solved = _elapsed(start)[0]
            self._replace_group(result)
            self.doc.refreshProjection()
            wall, cpu = _elapsed(start)
            # wall ms, CPU ms, solve CPU ms, then the wall ms by which the layers were read and the labels
            # solved (the rest is Krita changing the label layers), then the shapes removed and added and the
            # wall ms removing and adding them
            self.timings.append((wall, cpu, self.live.last_solve_ms, read, solved) + tuple(self.layer_ops))
            labelled = sum(layer.strokes for layer in result.layers)
            self.docker.status.setText("Live Smart Scribbles: %d labels, %d strokes labelled (%.0f ms)." % (len(result.layers), labelled, wall))
            host.trace("live update: %d labels in %.1f ms (CPU %.1f ms, solve %.1f ms)" % (len(result.layers), wall, cpu, self.live.last_solve_ms))
            return True
        except Exception as e:  # a timer must not raise into Krita
            self.check.setChecked(False)
            self.docker.status.setText("Live Smart Scribbles stopped: %s" % e)
            host.trace("live scribbles stopped: %s" % e)
            return False

    def _replace_group(self, result):
        """The label layers brought to `result`: in each kept layer only the strokes whose label changed are
        removed or added (result's `removed`/`added_svg`), a layer per new label, none for a label gone;
        the whole group is rebuilt only the first time or when the artist deleted a layer of it."""
        active = self.doc.activeNode()
        ops = self.layer_ops = [0, 0, 0.0, 0.0]  # shapes removed, added; ms removing, adding
        try:
            kept = self.group is not None and all(layer.label in self.layers or not layer.removed for layer in result.layers) and \
                {c.name() for c in self.group.childNodes()} >= {n.name() for n in self.layers.values()}
        except RuntimeError:  # the artist deleted the group
            kept = False
        if not kept:
            self._rebuild_group(result)
        else:
            for label in result.gone:
                gone = self.layers.pop(label, None)
                if gone is not None:
                    gone.remove()
            for layer in result.layers:
                node = self.layers.get(layer.label)
                if node is None:
                    self.layers[layer.label] = host.add_vector_layer(self.doc, self.group, layer.name or layer.label, layer.added_svg or layer.svg, sibling_unique=True)
                    continue
                a = time.perf_counter()
                if REMOVE_COST * len(layer.removed) > layer.strokes:
                    # Cheaper to make the layer again with the strokes that stay than to remove these one by one.
                    node.remove()
                    b = time.perf_counter()
                    svg = name_shapes(layer.svg, list(self.live.members.get(layer.label, {})))
                    self.layers[layer.label] = host.add_vector_layer(self.doc, self.group, layer.name or layer.label, svg, sibling_unique=True)
                    ops[1] += layer.strokes
                else:
                    if layer.removed:
                        gone = set(layer.removed)
                        for shape in node.shapes():
                            if shape.name() in gone:
                                shape.remove()
                    b = time.perf_counter()
                    if layer.added_svg:
                        node.addShapesFromSvg(layer.added_svg)
                    ops[1] += layer.added
                ops[0] += len(layer.removed)
                ops[2] += 1000.0 * (b - a)
                ops[3] += 1000.0 * (time.perf_counter() - b)
            if not result.layers and self.group is not None:
                self.group.remove()
                self.group, self.layers = None, {}
        if active is not None:
            # Krita makes a layer added by the API the active one once its events run: set the artist's
            # layer back after them, so the next scribble still goes onto the scribble layer.
            QTimer.singleShot(POLL_MS // 5, lambda: self._reactivate(active))

    def _rebuild_group(self, result):
        if self.group is not None:
            try:
                self.group.remove()
            except RuntimeError:  # the artist deleted it
                pass
        self.group, self.layers = None, {}
        if result.layers:
            self.group = host.add_group_above(self.doc, self.sketch, self.sketch.name() + " labels")
            start = time.perf_counter()
            for layer in result.layers:  # every shape named after its stroke, for the next updates' changes
                svg = name_shapes(layer.svg, list(self.live.members.get(layer.label, {})))
                self.layers[layer.label] = host.add_vector_layer(self.doc, self.group, layer.name or layer.label, svg, sibling_unique=True)
                self.layer_ops[1] += layer.strokes
            self.layer_ops[3] += 1000.0 * (time.perf_counter() - start)

    def _reactivate(self, node):
        try:
            if self.doc.activeNode() is None or self.doc.activeNode().name() != node.name():
                self.doc.setActiveNode(node)
        except RuntimeError:  # the document or the layer went away
            pass
