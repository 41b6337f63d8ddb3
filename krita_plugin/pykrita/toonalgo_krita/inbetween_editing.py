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
import threading
import time

from krita import Krita
from PyQt5.QtCore import Qt
from PyQt5.QtGui import QColor, QPainter, QPixmap
from PyQt5.QtWidgets import QComboBox, QFormLayout, QGroupBox, QLabel, QPushButton, QSpinBox

import toonalgo

from . import host, logic
from .edit_session import EASES, GUIDE_MODES, KEY_A_COLOUR, KEY_B_COLOUR, MODES, InbetweenEditor, edits_path
from .progress import Progress, run_with_progress

MODE_LABELS = {"correspondence": "Correspondence", "salient": "Salient points", "trajectory": "Trajectory",
               "occlusion": "Occluded line", "breakdown": "Breakdown", "timing": "Timing"}
NO_KEY_B = "(the layer's keyframes)"
APPLIED = "applied guide"  # the name a guide shape gets once applied (kept in the .kra)
# Hide the document's layers while the frames off screen are written (TOONALGO_KRITA_HIDE_WHILE_WRITING=0: not).
HIDE_WHILE_WRITING = os.environ.get("TOONALGO_KRITA_HIDE_WHILE_WRITING", "1") != "0"
GUIDE = "guide"  # an applied guide's name again once its apply is undone (applied by the next apply)


def _svg_page(doc):
    """The SVG header of a vector layer of `doc` (points: 72 per inch)."""
    w, h = doc.width() * 72.0 / doc.xRes(), doc.height() * 72.0 / doc.yRes()
    return '<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g">' % (w, h, w, h)


def shape_strokes(doc, shape):
    """A shape of a vector layer as [(points in px, width px)]."""
    g = toonalgo.Graph.from_svg(_svg_page(doc) + shape.toSvg() + "</svg>", doc.xRes())
    return [(s.points, max(1.0, sum(s.width) / len(s.width))) for s in g.strokes if len(s.points) >= 2]


class RenderAhead:
    """The editor's frames at `times` rendered in order on a worker thread (the module releases the GIL),
    two at a time on its two render threads, while the GUI thread writes the ones done into Krita."""

    def __init__(self, editor, times, chunk=2):
        self.frames, self.error, self.stopped = {}, None, False
        self.ready = threading.Condition()
        self.thread = threading.Thread(target=self._work, args=(editor, list(times), chunk), daemon=True)
        self.thread.start()

    def _work(self, editor, times, chunk):
        try:
            for i in range(0, len(times), chunk):
                if self.stopped:
                    return
                done = editor.render_times(times[i:i + chunk])
                with self.ready:
                    self.frames.update(done)
                    self.ready.notify_all()
        except BaseException as e:  # given to the GUI thread
            with self.ready:
                self.error = e
                self.ready.notify_all()

    def get(self, t):
        with self.ready:
            while t not in self.frames and self.error is None:
                self.ready.wait()
            if self.error is not None:
                raise self.error
            return self.frames.pop(t)

    def stop(self):
        """No more frames wanted; returns once the worker let go of the editor (at most one chunk)."""
        self.stopped = True
        self.thread.join()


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
        self.written = {}  # time → row hashes of the pixels the inbetween layer holds there (update_frames)
        self.inbetweens = self._existing(self.name + " inbetweens", "paintlayer")
        if self.inbetweens is None:
            frames_now = self.editor.render_times(self.editor.all_times())
            self.inbetweens = host.write_animated_layer(doc, self.source, self.name + " inbetweens", frames_now)
            self.written = {t: self._row_hashes(px) for t, px in frames_now.items()}
        else:  # saved with the document: what it holds is read back (no time switch), so a replay writes only what differs
            for t in self.editor.all_times():
                if self.inbetweens.hasKeyframeAtTime(t):
                    self.written[t] = self._row_hashes(host.pixels(doc, self.inbetweens, t))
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

    def update_frames(self, times, progress=None):
        """The inbetween layer's keyframes at `times` set to the editor's frames. Krita 5.1's API writes
        pixels only into the frame on screen, and switching the time costs a projection of the whole
        image, so: the frame on screen is rendered and written first (no switch) and shown; then the
        others, rendered ahead on a worker thread while this one writes, each written only where its
        rows changed and skipped when none did (row hashes of what was written last, `self.written`).
        Returns the seconds to the visible frame and to all frames (wall)."""
        start = time.perf_counter()
        now = self.doc.currentTime()
        visible = time.perf_counter() - start
        if now in times:
            self._write_rows(now, self.editor.render(now))
            self.doc.refreshProjection()
            visible = time.perf_counter() - start
            host.trace("visible frame %d written in %.3f s" % (now, visible))
        rest = [t for t in times if t != now]
        if not rest:
            return visible, visible
        switched = skipped = 0
        spent = [0.0, 0.0, 0.0, 0.0]  # wall s waiting for frames, in setCurrentTime, waitForDone (Krita's time switch), writing rows
        frames = RenderAhead(self.editor, rest)  # rendered on another thread while Krita switches and writes
        # A time switch makes Krita recomposite every visible layer at that frame (waitForDone: most of the
        # cost); with the layers hidden meanwhile it composites nothing. Pixels still go into the frame.
        shown = [node for node in self.doc.rootNode().childNodes() if node.visible()] if HIDE_WHILE_WRITING else []
        for node in shown:
            node.setVisible(False)
        try:
            told = 0.0
            for n, t in enumerate(rest):
                # The dialog (and its Cancel) every 0.1 s: each call runs Qt's events, a repaint of the window.
                if progress is not None and time.perf_counter() - told > 0.1:
                    told = time.perf_counter()
                    if progress(n / len(rest), "frame %d" % t) is False:
                        for late in rest[n:]:  # written at the next apply
                            self.written.pop(late, None)
                        break
                a = time.perf_counter()
                bgra = frames.get(t)
                b = time.perf_counter()
                spent[0] += b - a
                band = self._changed_rows(t, bgra)
                if band is None:
                    skipped += 1
                    continue
                b = time.perf_counter()
                self.doc.setCurrentTime(t)
                c = time.perf_counter()
                self.doc.waitForDone()
                d = time.perf_counter()
                self._write_rows(t, bgra, band)
                spent[1] += c - b
                spent[2] += d - c
                spent[3] += time.perf_counter() - d
                switched += 1
        finally:
            frames.stop()
            if self.doc.currentTime() != now:
                self.doc.setCurrentTime(now)
                self.doc.waitForDone()
            for node in shown:
                node.setVisible(True)
            self.doc.refreshProjection()
        total = time.perf_counter() - start
        host.trace("frames: %d written, %d unchanged; visible after %.3f s, all after %.3f s; waiting for renders %.3f s, setCurrentTime %.3f s, "
                   "waitForDone %.3f s, rows written %.3f s" % (switched, skipped, visible, total, *spent))
        return visible, total

    def _row_hashes(self, bgra):
        stride = 4 * self.doc.width()
        return [hash(bgra[y:y + stride]) for y in range(0, len(bgra), stride)]

    def _changed_rows(self, t, bgra):
        """(first row, end row) of `bgra` that differ from what frame t holds, None when none do."""
        old = self.written.get(t)
        new = self._row_hashes(bgra)
        if old is None or len(old) != len(new):
            return 0, len(new)
        changed = [y for y, (a, b) in enumerate(zip(old, new)) if a != b]
        return (changed[0], changed[-1] + 1) if changed else None

    def _write_rows(self, t, bgra, band=None):
        """The rows of `bgra` that changed (or band = (first, end row)) written into the frame on
        screen, time t; what it holds now remembered."""
        band = band or self._changed_rows(t, bgra)
        if band is None:
            return
        y0, y1 = band
        w, stride = self.doc.width(), 4 * self.doc.width()
        self.inbetweens.setPixelData(logic.from_bgra8(bgra[y0 * stride:y1 * stride], self.inbetweens.colorDepth()), 0, y0, w, y1 - y0)
        self.written[t] = self._row_hashes(bgra)

    def update_onion(self):
        bgra = self.editor.onion(self.current_time()).render(self.doc.width(), self.doc.height())
        self.onion.setPixelData(logic.from_bgra8(bgra, self.onion.colorDepth()), 0, 0, self.doc.width(), self.doc.height())
        self.doc.refreshProjection()

    def new_guides(self):
        """The guide shapes not applied yet, in drawing order (VectorLayer.shapes() keeps no order:
        new shapes go on top, so by z-index)."""
        return sorted((s for s in self.guides.shapes() if not s.name().startswith(APPLIED)), key=lambda s: s.zIndex())

    def apply(self, mode, ease="linear", progress=None):
        """The guides drawn since the last apply, by `mode`: [result dicts], and the seconds it took
        (wall, CPU of this process) from reading the guides to the frames updated; the wall seconds to
        the frame on screen updated are in `visible_after`. progress(fraction, stage) → False cancels
        the writing of the other frames (they are written at the next apply)."""
        wall, cpu = time.perf_counter(), time.process_time()
        now = self.current_time()
        k = self.editor.interval_at(now)
        results = []
        shapes = self.new_guides()
        self.editor.begin_step()
        host.trace("guides read: " + "; ".join("%s -> %s" % (tuple(round(v) for v in pts[0]), tuple(round(v) for v in pts[-1]))
                                              for shape in shapes for pts, _ in shape_strokes(self.doc, shape)))
        try:
            if mode == "timing":
                results.append(self.editor.set_ease(k, ease))
            elif mode == "breakdown":
                strokes = [s for shape in shapes for s in shape_strokes(self.doc, shape)]
                results.append(self.editor.add_breakdown(strokes, now))
            else:
                for shape in shapes:
                    for points, _ in shape_strokes(self.doc, shape):
                        results.append(self.editor.apply_guide(mode, points, now))
        except Exception:
            self.editor.end_step()  # what was applied before the failure stays one step
            raise
        for shape in shapes:
            self.editor.shapes_applied += 1
            shape.setName("%s %d" % (APPLIED, self.editor.shapes_applied))
        self.editor.end_step()
        self.visible_after = None
        if any(r.get("applied") for r in results):
            frames = self.editor.inbetween_times(k)
            # What the artist looks at first: the frame on screen and the onion skin, then the others.
            self.update_frames([t for t in frames if t == now])
            self.update_onion()
            self.visible_after = time.perf_counter() - wall
            self.update_frames([t for t in frames if t != now], progress)
            if self.path:
                self.editor.save(self.path)
            host.trace("interval %d: visible frame after %.3f s, all %d frames after %.3f s" % (k, self.visible_after, len(frames), time.perf_counter() - wall))
        return results, time.perf_counter() - wall, time.process_time() - cpu


    def undo(self, progress=None):
        """The last apply taken back (Krita 5.1's Python API puts no pixel or layer change of a plugin on
        Krita's undo stack, so the docker keeps its own, one step per apply): its guide shapes are drawn
        guides again, the frames of the intervals it touched and the onion skin updated. Returns the
        step ({} when there was none to undo)."""
        step = self.editor.undo()
        if not step:
            return {}
        for shape in self.guides.shapes():
            name = shape.name()
            number = name[len(APPLIED):].strip()
            if name.startswith(APPLIED) and number.isdigit() and step["shapes"] < int(number) <= step.get("shapes_end", step["shapes"]):
                shape.setName(GUIDE)
        frames = [t for k in step["intervals"] or [self.editor.interval_at(self.current_time())] for t in self.editor.inbetween_times(k)]
        now = self.current_time()
        self.update_frames([t for t in frames if t == now])
        self.update_onion()
        self.update_frames([t for t in frames if t != now], progress)
        if self.path:
            self.editor.save(self.path)
        return step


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
        self.undo_button = QPushButton("Undo last apply (Ctrl+Alt+Shift+U)")
        self.undo_button.clicked.connect(self.undo)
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
        f.addRow(self.undo_button)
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
        progress = Progress(self.docker, "Updating the inbetween frames")  # shown when it takes over 0.3 s
        try:
            results, wall, cpu = self.state.apply(mode, self.ease.currentText(), progress)
        except Exception as e:  # a message, never a traceback, for the artist
            self.status.setText("Guide not applied: %s" % e)
            return None
        finally:
            progress.close()
        lines = ["%s: %s" % (r.get("op") or mode, r.get("detail", "")) for r in results] or ["no new guide strokes on '%s'" % self.state.guides.name()]
        self.status.setText("\n".join(lines) + "\n(%.0f ms)" % (1000 * wall))
        host.trace("guide %s: %d result(s), %.3f s wall, %.3f s cpu" % (mode, len(results), wall, cpu))
        self.draw_chart()
        self.last = results, wall, cpu
        return self.last

    def undo(self):
        if self.state is None:
            self.status.setText("Press 'Edit inbetweens' first.")
            return None
        progress = Progress(self.docker, "Updating the inbetween frames")
        try:
            step = self.state.undo(progress)
        except Exception as e:  # a message, never a traceback, for the artist
            self.status.setText("Undo failed: %s" % e)
            return None
        finally:
            progress.close()
        self.status.setText("Took back the last apply." if step else "Nothing to undo.")
        self.draw_chart()
        return step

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
