"""Drives inbetween editing inside real Krita for tests/test_krita_inbetween_editing.cpp: with
TOONALGO_KRITA_EDIT_SELFTEST=job.json set, once the main window exists, the document is opened in a
view and, for each editing "scene" of the job (two vector keys), the docker's "Edit inbetweens" starts,
each guide of the job is drawn as a shape on the guides layer and applied in its mode through the
docker's action, and the inbetween layer's frames Krita holds are written out as PNGs with a window
screenshot. The document is saved, closed, opened again and its first scene's editing restarted (the
edits come back from the file). Krita exits with status 0 when every step ran."""
import json
import os
import traceback

from krita import Krita
from PyQt5.QtCore import Qt, QTimer
from PyQt5.QtGui import QImage
from PyQt5.QtWidgets import QApplication

import toonalgo

from . import host
from .selftest import _trace, _wait, open_job_document

_job = None


def arm(path):
    global _job
    _job = path
    Krita.instance().notifier().windowCreated.connect(lambda: QTimer.singleShot(1500, _run))


def _frame_png(doc, layer, t, path):
    """The pixels Krita holds for the layer at frame t (an exact keyframe), as a PNG."""
    w, h = doc.width(), doc.height()
    data = bytes(layer.pixelDataAtTime(0, 0, w, h, t))
    if layer.colorDepth() == "U16":
        data = data[1::2]
    QImage(data, w, h, 4 * w, QImage.Format_ARGB32).copy().save(path)


def _screenshot(window, path, width=900):
    """The window, scaled and in 256 colours: a small PNG for the manual."""
    img = window.qwindow().grab().toImage().scaledToWidth(width, Qt.SmoothTransformation)
    img.convertToFormat(QImage.Format_Indexed8, Qt.ThresholdDither).save(path)


def _draw_guide(doc, layer, points):
    g = toonalgo.Graph(doc.width(), doc.height())
    g.add_stroke([tuple(p) for p in points], 3.0, "#1f4fd8")
    layer.addShapesFromSvg(g.to_krita_svg(doc.width(), doc.height(), doc.xRes()))


def _scene(app, window, doc, docker, scene, out, job):
    panel = docker.editing
    docker.refresh()
    panel.source.setCurrentText(scene["key_a"])
    panel.key_b.setCurrentText(scene["key_b"])
    panel.frames.setValue(scene["frames"])
    _trace(job, "edit %s" % scene["key_a"])
    state = docker.edit_inbetweens()
    if state is None:
        raise RuntimeError("editing did not start: " + panel.status.text())
    for _, node in host.all_nodes(doc):  # the onion skin shows the keys; other scenes stay out of sight
        if node.name() != "Background" and not node.name().startswith(scene["key_a"] + " "):
            node.setVisible(False)
    doc.setCurrentTime(scene["show"])
    doc.waitForDone()
    stem = os.path.join(job["shots"], scene["name"])
    for t in scene["frames_out"]:
        _frame_png(doc, state.inbetweens, t, "%s_start_f%d.png" % (stem, t))
    out["restored_" + scene["name"]] = len(state.restored)
    steps = []
    for n, step in enumerate(scene["steps"]):
        doc.setCurrentTime(step.get("time", scene["show"]))
        doc.waitForDone()
        for points in step.get("guides", []):
            _draw_guide(doc, state.guides, points)
        _wait(300)
        panel.set_mode(step["mode"])
        if step.get("ease"):
            panel.ease.setCurrentText(step["ease"])
        _trace(job, "apply %s" % step["mode"])
        action = Krita.instance().action("toonalgo_apply_guide")
        out.setdefault("action_found", action is not None)
        if action is not None:
            action.trigger()  # as the shortcut does
        else:
            docker.apply_guide()
        if panel.last is None:
            raise RuntimeError("the guide was not applied: " + panel.status.text())
        results, wall, cpu = panel.last
        doc.setCurrentTime(scene["show"])
        doc.waitForDone()
        _wait(800)  # vector layers rasterize asynchronously
        for t in scene["frames_out"]:
            _frame_png(doc, state.inbetweens, t, "%s_%d_%s_f%d.png" % (stem, n, step["mode"], t))
        if step.get("screenshot"):
            _screenshot(window, os.path.join(job["shots"], step["screenshot"]))
        steps.append({"mode": step["mode"], "results": results, "wall": wall, "cpu": cpu, "visible": state.visible_after, "status": panel.status.text()})
    if scene.get("undo"):  # the last apply taken back through the plugin's undo action
        import time

        doc.setCurrentTime(scene["show"])
        doc.waitForDone()
        _trace(job, "undo")
        start = time.perf_counter()
        Krita.instance().action("toonalgo_undo_guide").trigger()
        out["undo_" + scene["name"]] = {"status": panel.status.text(), "wall": time.perf_counter() - start,
                                        "steps_left": len(state.editor.steps), "edits_left": len(state.editor.edits),
                                        "guide_names": sorted(s.name() for s in state.guides.shapes())}
        _wait(800)
        for t in scene["frames_out"]:
            _frame_png(doc, state.inbetweens, t, "%s_undo_f%d.png" % (stem, t))
    out[scene["name"]] = steps
    out["edits_file_" + scene["name"]] = state.path
    return state


def _run():
    result = {"ok": False}
    job = {}
    try:
        with open(_job) as f:
            job = json.load(f)
        app, window, doc, docker = open_job_document(job, (1400, 900))
        for scene in job["scenes"]:
            _scene(app, window, doc, docker, scene, result, job)
        docker.grab().save(os.path.join(job["shots"], "editing_docker.png"))
        # The editing section alone, in few colours: a small picture for the manual.
        docker.editing.grab().toImage().convertToFormat(QImage.Format_Indexed8, Qt.ThresholdDither).save(os.path.join(job["shots"], "krita-edit-docker.png"))
        _trace(job, "save")
        doc.setBatchmode(True)
        result["saved"] = bool(doc.save())
        doc.waitForDone()
        path = doc.fileName()
        doc.close()
        _wait(500)
        # Reload: the first scene's editing comes back from its edits file, frames and all.
        again = app.openDocument(path)
        window.addView(again)
        app.setActiveDocument(again)
        _wait(1000)
        first = dict(job["scenes"][0], steps=[], name="reloaded")
        _scene(app, window, again, docker, first, result, job)
        result["ok"] = result["saved"]
    except Exception:
        result["error"] = traceback.format_exc()
    with open(job.get("result", _job + ".result.json"), "w") as f:
        json.dump(result, f, indent=1)
    QApplication.processEvents()
    os._exit(0 if result["ok"] else 1)
