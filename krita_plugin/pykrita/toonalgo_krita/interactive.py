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
from .live_scribbles import PART_PREFIX, LiveSegmentation

POLL_MS = 250  # how often a watched layer is read (a change shows within this plus the update)
STALE = "toonalgo-stale"  # a live label layer's replaced shape, hidden until the next idle poll removes it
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
    the sketch's kept precompute (toonalgo.Scribbler) and the label layers of the group "⟨sketch⟩ labels"
    whose strokes changed get their new shapes (one per width class, live_scribbles.py)."""

    def __init__(self, docker, form):
        self.docker, self.live, self.group = docker, None, None
        self.timings = []  # a dict per update: scribble read → label layers changed (wall and CPU ms, by stage)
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
            self.sketch_svg = self.sketch.toSvg()
            self.live = LiveSegmentation(self.sketch_svg, doc.width(), doc.height(), doc.xRes(), "local" if d.local.isChecked() else "global")
        except (ValueError, toonalgo.Error) as e:
            d.status.setText("Live Smart Scribbles: %s." % e)
            host.trace("live scribbles: %s" % e)
            self.check.setChecked(False)
            return
        self.drawn, self.group, self.layers, self.last_look_ms, self.polls = None, None, {}, 0.0, 0
        self.stale, self.cleanups = False, []  # hidden old shapes waiting for removal; (removed, wall ms) per removal
        self.timer.start()
        self.poll()

    def stop(self):
        self.timer.stop()
        self.live = None
        if getattr(self, "stale", False):
            self._remove_stale()

    def _remove_stale(self):
        """Removes the label layers' hidden old shapes (named STALE by an update); times it in `cleanups`."""
        start = time.perf_counter()
        removed = 0
        for node in self.layers.values():
            try:
                for shape in node.shapes():
                    if shape.name() == STALE:
                        removed += shape.remove()
            except RuntimeError:  # the artist deleted the layer
                pass
        self.stale = False
        self.cleanups.append((removed, 1000.0 * (time.perf_counter() - start)))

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
            thread = time.thread_time()  # the GUI thread's own CPU (process time adds Krita's worker threads)
            self.polls += 1
            drawn = self._signature(self.scribbles)
            rebuild = False
            if drawn == self.drawn and self.polls % SKETCH_EVERY == 0:
                # The sketch (large: its SVG takes 20–45 ms to read on 830 strokes) changes rarely: looked at on
                # every 8th poll, and only on one that found no new scribble, so its read never delays an update.
                svg = self.sketch.toSvg()
                if svg != self.sketch_svg:  # the sketch itself was edited: a new precompute, every label layer anew
                    self.sketch_svg, rebuild = svg, True
                    self.live = LiveSegmentation(svg, self.doc.width(), self.doc.height(), self.doc.xRes(), self.live.locality)
            if drawn == self.drawn and not rebuild:
                if self.stale:
                    self._remove_stale()
                self.last_look_ms = _elapsed(start)[0]  # what a poll costs when nothing changed
                return False
            self.drawn = drawn
            scribbles = host.scribbles_of(self.doc, self.scribbles)
            read = _elapsed(start)
            result = self.live.update(scribbles)
            if result is None:
                return False
            solved = _elapsed(start)
            stages = self._replace_group(result, rebuild)
            wall, cpu = _elapsed(start)
            # Wall and CPU ms of the whole update, the solve's CPU ms, the wall ms by which the scribbles were
            # read and the labels solved (with the label layers' SVG), and what changing Krita's layers took.
            self.timings.append(dict(wall=wall, cpu=cpu, thread_cpu=1000.0 * (time.thread_time() - thread), solve_cpu=self.live.last_solve_ms,
                                     read=read[0], solved=solved[0], solved_cpu=solved[1], **stages))
            labelled = sum(layer.strokes for layer in result.layers)
            self.docker.status.setText("Live Smart Scribbles: %d labels, %d strokes labelled (%.0f ms)." % (len(result.layers), labelled, wall))
            host.trace("live update: %d labels in %.1f ms (CPU %.1f ms, solve %.1f ms)" % (len(result.layers), wall, cpu, self.live.last_solve_ms))
            return True
        except Exception as e:  # a timer must not raise into Krita
            self.check.setChecked(False)
            self.docker.status.setText("Live Smart Scribbles stopped: %s" % e)
            host.trace("live scribbles stopped: %s" % e)
            return False

    def _replace_group(self, result, rebuild=False):
        """The label layers brought to `result`: a kept layer whose strokes changed gets its new shapes (its
        old PART_PREFIX shapes hidden, to be removed on the next idle poll; the new ones added in one
        addShapesFromSvg, whatever the number of strokes), a layer per new label, none for a label
        gone; the whole group is rebuilt the first time, after a sketch edit, or when the artist deleted
        part of it. Returns what it did: layers changed, shapes removed and added, wall ms for each."""
        active = self.doc.activeNode()
        stages = dict(layers_changed=0, shapes_removed=0, shapes_added=0, removing=0.0, adding=0.0)
        try:
            kept = not rebuild and self.group is not None and \
                {c.name() for c in self.group.childNodes()} >= {n.name() for n in self.layers.values()}
        except RuntimeError:  # the artist deleted the group
            kept = False
        if not kept:
            self._rebuild_group(result, stages)
        else:
            for label in result.gone:
                gone = self.layers.pop(label, None)
                if gone is not None:
                    gone.remove()
            for layer in result.layers:
                node = self.layers.get(layer.label)
                a = time.perf_counter()
                if node is None:
                    self.layers[layer.label] = host.add_vector_layer(self.doc, self.group, layer.name or layer.label, layer.svg, sibling_unique=True)
                    b = a
                elif layer.changed:
                    # Krita 5.1.5's Shape.remove runs a command stroke and waits for the image (for the
                    # rasterization of the shapes just added too): the old shapes are hidden and renamed now,
                    # at no wait, and removed on the next poll that finds nothing new (_remove_stale).
                    for shape in node.shapes():
                        if shape.name().startswith(PART_PREFIX):
                            shape.setVisible(False)
                            shape.setName(STALE)
                            shape.update()
                            stages["shapes_removed"] += 1
                            self.stale = True
                    b = time.perf_counter()
                    node.addShapesFromSvg(layer.svg)
                else:
                    continue
                stages["layers_changed"] += 1
                stages["shapes_added"] += layer.svg.count("<path ")
                stages["removing"] += 1000.0 * (b - a)
                stages["adding"] += 1000.0 * (time.perf_counter() - b)
            if not result.layers and self.group is not None:
                self.group.remove()
                self.group, self.layers = None, {}
        if active is not None:
            # Krita makes a layer added by the API the active one once its events run: set the artist's
            # layer back after them, so the next scribble still goes onto the scribble layer.
            QTimer.singleShot(POLL_MS // 5, lambda: self._reactivate(active))
        return stages

    def _rebuild_group(self, result, stages):
        if self.group is not None:
            try:
                self.group.remove()
            except RuntimeError:  # the artist deleted it
                pass
        self.group, self.layers = None, {}
        if result.layers:
            self.group = host.add_group_above(self.doc, self.sketch, self.sketch.name() + " labels")
            start = time.perf_counter()
            for layer in result.layers:
                self.layers[layer.label] = host.add_vector_layer(self.doc, self.group, layer.name or layer.label, layer.svg, sibling_unique=True)
                stages["layers_changed"] += 1
                stages["shapes_added"] += layer.svg.count("<path ")
            stages["adding"] += 1000.0 * (time.perf_counter() - start)

    def _reactivate(self, node):
        try:
            if self.doc.activeNode() is None or self.doc.activeNode().name() != node.name():
                self.doc.setActiveNode(node)
        except RuntimeError:  # the document or the layer went away
            pass
