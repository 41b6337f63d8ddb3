"""The ToonAlgo docker: Smart Scribbles, Vectorize line art, Inbetween and Denoise, with the choices
remembered in Krita's settings."""
from krita import DockWidget, Krita
from PyQt5.QtWidgets import (QCheckBox, QComboBox, QDoubleSpinBox, QFormLayout, QGroupBox, QLabel, QPushButton,
                             QVBoxLayout, QWidget)

from . import host
from .inbetween_editing import EditingPanel
from .interactive import JunctionEditor, LiveScribbles
from .progress import run_with_progress

SETTINGS = "toonalgo"


def _setting(key, default):
    return Krita.instance().readSetting(SETTINGS, key, default)


def _save(key, value):
    Krita.instance().writeSetting(SETTINGS, key, str(value))


class ToonAlgoDocker(DockWidget):
    def __init__(self):
        super().__init__()
        self.setWindowTitle("ToonAlgo")
        root = QWidget(self)
        box = QVBoxLayout(root)

        seg = QGroupBox("Smart Scribbles")
        f = QFormLayout(seg)
        self.sketch = QComboBox()
        self.scribbles = QComboBox()
        self.local = QCheckBox("Local scribbles (only nearby strokes)")
        self.local.setChecked(_setting("local", "false") == "true")
        self.masks = QCheckBox("Area masks (LazyBrush)")
        self.masks.setChecked(_setting("masks", "false") == "true")
        self.segment_button = QPushButton("Segment")
        self.segment_button.clicked.connect(self.smart_scribbles)
        f.addRow("Sketch (vector)", self.sketch)
        f.addRow("Scribbles", self.scribbles)
        f.addRow(self.local)
        f.addRow(self.masks)
        f.addRow(self.segment_button)
        self.live_scribbles = LiveScribbles(self, f)
        box.addWidget(seg)

        vec = QGroupBox("Vectorize line art")
        f = QFormLayout(vec)
        self.ink = QComboBox()
        self.base = QCheckBox("Base method (no reverse drawing)")
        self.base.setChecked(_setting("base", "false") == "true")
        self.vectorize_button = QPushButton("Vectorize")
        self.vectorize_button.clicked.connect(self.vectorize)
        f.addRow("Line art (paint)", self.ink)
        f.addRow(self.base)
        f.addRow(self.vectorize_button)
        self.junction_editor = JunctionEditor(self, f)
        box.addWidget(vec)

        anim = QGroupBox("Animation")
        f = QFormLayout(anim)
        self.animated = QComboBox()
        self.level = QDoubleSpinBox()
        self.level.setRange(0.0, 1.0)
        self.level.setSingleStep(0.25)
        self.level.setValue(float(_setting("level", "1.0")))
        self.inbetween_button = QPushButton("Inbetween keys")
        self.inbetween_button.clicked.connect(self.inbetween)
        self.denoise_button = QPushButton("Denoise")
        self.denoise_button.clicked.connect(self.denoise)
        f.addRow("Animated paint layer", self.animated)
        f.addRow(self.inbetween_button)
        f.addRow("Noise reduction", self.level)
        f.addRow(self.denoise_button)
        box.addWidget(anim)
        self.editing = EditingPanel(self)  # inbetween editing with guide strokes (inbetween_editing.py)
        box.addWidget(self.editing)

        self.status = QLabel("")
        self.status.setWordWrap(True)
        box.addWidget(self.status)
        refresh = QPushButton("Refresh layers")
        refresh.clicked.connect(self.refresh)
        box.addWidget(refresh)
        box.addStretch(1)
        self.setWidget(root)

    # Krita calls this when the active view changes.
    def canvasChanged(self, canvas):
        self.refresh()

    def _fill(self, combo, names, key):
        wanted = combo.currentText() or _setting(key, "")
        combo.clear()
        combo.addItems(names)
        if wanted in names:
            combo.setCurrentText(wanted)

    def refresh(self):
        doc = Krita.instance().activeDocument()
        if doc is None:
            for c in (self.sketch, self.scribbles, self.ink, self.animated):
                c.clear()
            self.editing.refresh(None)
            return
        vectors = host.layer_names(doc, ("vectorlayer",))
        paints = host.layer_names(doc, ("paintlayer",))
        self._fill(self.sketch, vectors, "sketch")
        self._fill(self.scribbles, vectors + paints + host.layer_names(doc, ("grouplayer",)), "scribbles")  # a group: one label per named layer
        self._fill(self.ink, paints, "ink")
        self._fill(self.animated, [p for p in paints if host.find_node(doc, p).animated()], "animated")
        self.editing.refresh(doc)

    def _doc(self):
        doc = Krita.instance().activeDocument()
        if doc is None:
            self.status.setText("Open a document first.")
        return doc

    def _run(self, title, settings, work, message, refresh=True):
        """One tool on the active document: remember its settings, run it with progress, report."""
        doc = self._doc()
        if doc is None:
            return None
        for key, value in settings:
            _save(key, value)
        result = run_with_progress(self, title, lambda p: work(doc, p))
        if result is not None:
            self.status.setText(message(result))
            if refresh:
                self.refresh()
        return result

    def smart_scribbles(self):
        sketch, scribbles, local, masks = self.sketch.currentText(), self.scribbles.currentText(), self.local.isChecked(), self.masks.isChecked()
        return self._run("Smart Scribbles",
                         (("sketch", sketch), ("scribbles", scribbles), ("local", str(local).lower()), ("masks", str(masks).lower())),
                         lambda doc, p: host.run_smart_scribbles(doc, sketch, scribbles, local, masks, p),
                         lambda r: "Smart Scribbles: %d labels, %d strokes left unlabelled." % (len(r.layers), r.unlabelled))

    def vectorize(self):
        ink, base = self.ink.currentText(), self.base.isChecked()
        count = self._run("Vectorize", (("ink", ink), ("base", str(base).lower())),
                          lambda doc, p: host.run_vectorize(doc, ink, base, p),
                          lambda n: "Vectorize: %d strokes in a new vector layer." % n)
        if count is not None and not base and self.junction_editor.show_markers(self._doc()) is not None:
            self.status.setText(self.status.text() + " Draw guides through junctions on the junctions layer to change them.")
        return count

    def apply_junction_guides(self):
        return self.junction_editor.apply()

    def toggle_live_scribbles(self):
        self.live_scribbles.check.toggle()

    def inbetween(self):
        animated = self.animated.currentText()
        return self._run("Inbetween", (("animated", animated),),
                         lambda doc, p: host.run_inbetween(doc, animated, p),
                         lambda n: "Inbetween: %d new frames." % n, refresh=False)

    def denoise(self):
        animated, level = self.animated.currentText(), self.level.value()
        return self._run("Denoise", (("animated", animated), ("level", level)),
                         lambda doc, p: host.run_denoise(doc, animated, level, p),
                         lambda n: "Denoise: %d frames." % n, refresh=False)

    def edit_inbetweens(self):
        return self.editing.start()

    def apply_guide(self):
        return self.editing.apply()

    def undo_guide(self):
        return self.editing.undo()
