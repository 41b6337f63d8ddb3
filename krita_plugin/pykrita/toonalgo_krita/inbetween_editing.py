"""The docker's "Edit inbetweens" state (issue 20, seed 6.4): guide strokes drawn on a vector layer
"⟨layer⟩ guides" above an onion skin of the two keys (key A red, key B green, the current inbetween
in ink); a mode selector says what the next guides mean; "Apply guide" (action toonalgo_apply_guide,
Ctrl+Alt+Shift+G) recomputes the inbetweens and updates the frames of "⟨layer⟩ inbetweens". The edits
are saved beside the document (DOC.kra.⟨layer⟩.toonalgo-edits.json, the CLI's edits format; written
again when the document is saved under another name) and replayed when editing starts again on the
same layer.

Keys: an animated paint layer's keyframes (vectorized), or two vector layers (key A, key B) with the
number of frames between them."""
import os
import time

from krita import Krita
from PyQt5.QtCore import Qt
from PyQt5.QtGui import QColor, QPainter, QPixmap
from PyQt5.QtWidgets import QComboBox, QFormLayout, QGroupBox, QLabel, QPushButton, QSpinBox

import toonalgo

from . import host, logic
from .edit_session import EASES, GUIDE_MODES, KEY_A_COLOUR, KEY_B_COLOUR, MODES, InbetweenEditor, edits_path
from .progress import run_with_progress

MODE_LABELS = {"correspondence": "Correspondence", "salient": "Salient points", "trajectory": "Trajectory",
               "occlusion": "Occluded line", "breakdown": "Breakdown", "timing": "Timing"}
NO_KEY_B = "(the layer's keyframes)"
APPLIED = "applied guide"  # the name a guide shape gets once applied (kept in the .kra)


def _svg_page(doc):
    """The SVG header of a vector layer of `doc` (points: 72 per inch)."""
    w, h = doc.width() * 72.0 / doc.xRes(), doc.height() * 72.0 / doc.yRes()
    return '<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g">' % (w, h, w, h)


def shape_strokes(doc, shape):
    """A shape of a vector layer as [(points in px, width px)]."""
    g = toonalgo.Graph.from_svg(_svg_page(doc) + shape.toSvg() + "</svg>", doc.xRes())
    return [(s.points, max(1.0, sum(s.width) / len(s.width))) for s in g.strokes if len(s.points) >= 2]


class EditState:
    """One editing state: the editor, its three layers, and how many guide shapes were applied."""

    def __init__(self, doc, source_name, key_b_name, frames, progress=None):
        self.doc = doc
        self.source = host.find_node(doc, source_name)
        w, h = doc.width(), doc.height()
        if key_b_name and key_b_name != NO_KEY_B:
            key_b = host.find_node(doc, key_b_name)
            for layer in (self.source, key_b):
                if layer.type() != "vectorlayer":
                    raise ValueError("'%s' is not a vector layer: two keys are two vector layers" % layer.name())
            start = doc.fullClipRangeStartTime()
            keys = {start: self._vector_key(self.source), start + frames + 1: self._vector_key(key_b)}
            self.name = self.source.name()
        else:
            if self.source.type() != "paintlayer" or not self.source.animated():
                raise ValueError("'%s' is not an animated paint layer (or pick a second vector layer as key B)" % source_name)
            pixels = host.keyframes_of(doc, self.source)
            keys = {}
            for n, t in enumerate(sorted(pixels)):
                if progress and progress(0.8 * n / len(pixels), "vectorizing keys") is False:
                    raise toonalgo.Cancelled("cancelled by the user")
                keys[t] = toonalgo.vectorize(pixels[t], w, h)
            self.name = self.source.name()
        self.editor = InbetweenEditor(keys, w, h, source="%s|%s|%d" % (source_name, key_b_name or "", frames))
        self.restored = []
        self.path = edits_path(doc.fileName(), self.name) if doc.fileName() else ""
        if self.path and os.path.exists(self.path):
            saved = InbetweenEditor.load(self.path)
            if saved.get("source") == self.editor.source:
                self.restored = self.editor.replay(saved)
        # The layers: inbetweens (every frame, keys included), the onion skin, the guides on top.
        frames_now = {t: self.editor.render(t) for t in self.editor.all_times()}
        self.inbetweens = self._existing(self.name + " inbetweens", "paintlayer") or host.write_animated_layer(doc, self.source, self.name + " inbetweens", frames_now)
        # The onion skin is pixels: a few hundred strokes as vector shapes take seconds to replace.
        self.onion = self._existing(self.name + " onion", "paintlayer") or host.add_paint_layer(
            doc, self.source.parentNode(), self.name + " onion", self.editor.onion(self.current_time()).render(w, h), self.inbetweens)
        self.guides = self._existing(self.name + " guides", "vectorlayer") or self._new_vector_layer(self.name + " guides", self.onion)
        # Guide shapes saved with the document were applied already (named so; their edits were replayed).
        if self.restored:
            self.update_frames(self.editor.all_times())
        self.update_onion()
        # Not doc.setActiveNode(self.guides): for a layer just added it trips Krita 5.1's node manager
        # (a safe-assert dialog, "shape" in kis_node_manager.cpp); the artist clicks the guides layer.
        Krita.instance().notifier().imageSaved.connect(self._saved)

    def _saved(self, filename):
        """The document saved (perhaps under a new name): its edits go beside it."""
        try:
            if filename and self.doc.fileName() == filename:
                self.path = edits_path(filename, self.name)
                self.editor.save(self.path)
        except RuntimeError:  # the document was closed: nothing to follow
            pass

    def _existing(self, name, kind):
        for _, node in host.all_nodes(self.doc):
            if node.name() == name and node.type() == kind:
                return node
        return None

    def _new_vector_layer(self, name, above):
        layer = self.doc.createVectorLayer(host.unique_name(self.doc, name))
        self.source.parentNode().addChildNode(layer, above)
        return layer

    def _vector_key(self, layer):
        g = toonalgo.Graph.from_svg(layer.toSvg(), self.doc.xRes())
        g.width, g.height = self.doc.width(), self.doc.height()
        if len(g) == 0:
            raise ValueError("the vector layer '%s' has no strokes" % layer.name())
        return g

    def current_time(self):
        return self.doc.currentTime()

    def update_frames(self, times, interval=None):
        """Each frame's pixels written into the inbetween layer's keyframe at that time (an interval's
        inbetweens are rendered in one call, on two threads)."""
        start = time.perf_counter()
        back = self.doc.currentTime()
        w, h = self.doc.width(), self.doc.height()
        depth = self.inbetweens.colorDepth()
        pixels = self.editor.render_interval(interval) if interval is not None else {t: self.editor.render(t) for t in times}
        rendered = {t: logic.from_bgra8(pixels[t], depth) for t in times}
        host.trace("%d frames rendered in %.3f s" % (len(times), time.perf_counter() - start))
        for t in times:
            self.doc.setCurrentTime(t)
            self.doc.waitForDone()
            self.inbetweens.setPixelData(rendered[t], 0, 0, w, h)
        self.doc.setCurrentTime(back)
        self.doc.waitForDone()
        self.doc.refreshProjection()

    def update_onion(self):
        bgra = self.editor.onion(self.current_time()).render(self.doc.width(), self.doc.height())
        self.onion.setPixelData(logic.from_bgra8(bgra, self.onion.colorDepth()), 0, 0, self.doc.width(), self.doc.height())
        self.doc.refreshProjection()

    def new_guides(self):
        """The guide shapes not applied yet, in drawing order (VectorLayer.shapes() keeps no order:
        new shapes go on top, so by z-index)."""
        return sorted((s for s in self.guides.shapes() if not s.name().startswith(APPLIED)), key=lambda s: s.zIndex())

    def apply(self, mode, ease="linear"):
        """The guides drawn since the last apply, by `mode`: [result dicts], and the seconds it took
        (wall, CPU of this process) from reading the guides to the frames updated."""
        wall, cpu = time.perf_counter(), time.process_time()
        now = self.current_time()
        k = self.editor.interval_at(now)
        results = []
        shapes = self.new_guides()
        host.trace("guides read: " + "; ".join("%s -> %s" % (tuple(round(v) for v in pts[0]), tuple(round(v) for v in pts[-1]))
                                              for shape in shapes for pts, _ in shape_strokes(self.doc, shape)))
        if mode == "timing":
            results.append(self.editor.set_ease(k, ease))
        elif mode == "breakdown":
            strokes = [s for shape in shapes for s in shape_strokes(self.doc, shape)]
            results.append(self.editor.add_breakdown(strokes, now))
        else:
            for shape in shapes:
                for points, _ in shape_strokes(self.doc, shape):
                    results.append(self.editor.apply_guide(mode, points, now))
        for shape in shapes:
            self.editor.shapes_applied += 1
            shape.setName("%s %d" % (APPLIED, self.editor.shapes_applied))
        if any(r.get("applied") for r in results):
            written = time.perf_counter()
            self.update_frames(self.editor.inbetween_times(k), k)
            host.trace("frames of interval %d written in %.3f s" % (k, time.perf_counter() - written))
            if self.path:
                self.editor.save(self.path)
            self.update_onion()
        return results, time.perf_counter() - wall, time.process_time() - cpu


class EditingPanel(QGroupBox):
    """The docker's section: source, key B, frames, Start; mode, ease, Apply; the timing chart."""

    def __init__(self, docker):
        super().__init__("Edit inbetweens")
        self.docker = docker
        self.state = None
        self.last = None  # the last apply: (results, wall s, CPU s)
        f = QFormLayout(self)
        self.source = QComboBox()
        self.key_b = QComboBox()
        self.frames = QSpinBox()
        self.frames.setRange(1, 500)
        self.frames.setValue(int(docker_setting("edit_frames", "7")))
        self.start_button = QPushButton("Edit inbetweens")
        self.start_button.clicked.connect(self.start)
        self.mode = QComboBox()
        for m in MODES:
            self.mode.addItem(MODE_LABELS[m], m)
        self.ease = QComboBox()
        self.ease.addItems(EASES)
        self.apply_button = QPushButton("Apply guide (Ctrl+Alt+Shift+G)")
        self.apply_button.clicked.connect(self.apply)
        self.chart = QLabel()
        self.status = QLabel("")
        self.status.setWordWrap(True)
        f.addRow("Keys (animated paint or vector A)", self.source)
        f.addRow("Key B (vector)", self.key_b)
        f.addRow("Frames between vector keys", self.frames)
        f.addRow(self.start_button)
        f.addRow("Guide mode", self.mode)
        f.addRow("Ease (timing)", self.ease)
        f.addRow(self.apply_button)
        f.addRow("Timing", self.chart)
        f.addRow(self.status)

    def refresh(self, doc):
        if doc is None:
            self.source.clear()
            self.key_b.clear()
            return
        paints = [p for p in host.layer_names(doc, ("paintlayer",)) if host.find_node(doc, p).animated() and not p.endswith(" inbetweens")]
        vectors = [v for v in host.layer_names(doc, ("vectorlayer",)) if not v.endswith((" guides", " onion"))]
        for combo, names in ((self.source, paints + vectors), (self.key_b, [NO_KEY_B] + vectors)):
            wanted = combo.currentText()
            combo.clear()
            combo.addItems(names)
            if wanted in names:
                combo.setCurrentText(wanted)

    def set_mode(self, mode):
        self.mode.setCurrentIndex(MODES.index(mode))

    def start(self):
        doc = Krita.instance().activeDocument()
        if doc is None:
            self.status.setText("Open a document first.")
            return None
        source, key_b, frames = self.source.currentText(), self.key_b.currentText(), self.frames.value()
        Krita.instance().writeSetting("toonalgo", "edit_frames", str(frames))
        state = run_with_progress(self.docker, "Edit inbetweens", lambda p: EditState(doc, source, key_b, frames, p))
        if state is None:
            return None
        self.state = state
        restored = " (%d saved edits replayed)" % len(state.restored) if state.restored else ""
        self.status.setText("Editing '%s': draw guides on '%s', pick a mode, apply%s." % (state.name, state.guides.name(), restored))
        self.draw_chart()
        return state

    def apply(self):
        self.last = None
        if self.state is None:
            self.status.setText("Press 'Edit inbetweens' first.")
            return None
        mode = self.mode.currentData()
        try:
            results, wall, cpu = self.state.apply(mode, self.ease.currentText())
        except Exception as e:  # a message, never a traceback, for the artist
            self.status.setText("Guide not applied: %s" % e)
            return None
        lines = ["%s: %s" % (r.get("op") or mode, r.get("detail", "")) for r in results] or ["no new guide strokes on '%s'" % self.state.guides.name()]
        self.status.setText("\n".join(lines) + "\n(%.0f ms)" % (1000 * wall))
        host.trace("guide %s: %d result(s), %.3f s wall, %.3f s cpu" % (mode, len(results), wall, cpu))
        self.draw_chart()
        self.last = results, wall, cpu
        return self.last

    def draw_chart(self):
        """The interval's spacing: a tick per frame on a line from key A (left) to key B (right)."""
        if self.state is None:
            return
        k = self.state.editor.interval_at(self.state.current_time())
        timing = self.state.editor.sessions[k].timing
        pm = QPixmap(220, 28)
        pm.fill(Qt.white)
        p = QPainter(pm)
        p.setPen(QColor("#444444"))
        p.drawLine(10, 14, 210, 14)
        p.setPen(QColor(KEY_A_COLOUR))
        p.drawLine(10, 4, 10, 24)
        p.setPen(QColor(KEY_B_COLOUR))
        p.drawLine(210, 4, 210, 24)
        p.setPen(QColor("#000000"))
        for t in timing:
            x = int(10 + 200 * t)
            p.drawLine(x, 8, x, 20)
        p.end()
        self.chart.setPixmap(pm)


def docker_setting(key, default):
    return Krita.instance().readSetting("toonalgo", key, default)


__all__ = ["EditingPanel", "EditState", "GUIDE_MODES", "MODES"]
