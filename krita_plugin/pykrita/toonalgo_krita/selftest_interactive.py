"""The interactive tools inside real Krita, for tests/test_krita_interactive.cpp (selftest.py runs this
when the job says "scenario": "interactive"):
  1. junction choices: Vectorize the line art, check the markers layer, draw a guide on it (a path shape
     added to the layer, as the path tools add one), wait for the docker's poll to apply it;
  2. Smart Scribbles on a sketch whose scribbles are a group of named layers (label layers take the names);
  3. live Smart Scribbles: scribbles added to a vector layer one by one while Live is on.
Screenshots after 1 and 3; the document is saved for the C++ side to check."""
import json
import time

from PyQt5.QtCore import Qt


def _shot(window, path, width=900):
    """The window, scaled to `width` px and saved with few colours (small PNGs for the manual)."""
    from PyQt5.QtGui import QImage

    image = window.qwindow().grab().toImage().scaledToWidth(width, Qt.SmoothTransformation)
    image.convertToFormat(QImage.Format_Indexed8, Qt.ThresholdDither).save(path)


def _show_only(doc, names):
    """Top-level layers: only `names` (and the paper) visible, for a readable screenshot."""
    for node in doc.rootNode().childNodes():
        node.setVisible(node.name() in names or node.name() == "Background")
    doc.refreshProjection()


def _wait_for(wait, condition, ms=5000, step=100):
    spent = 0
    while not condition() and spent < ms:
        wait(step)
        spent += step
    return condition()


def run(job, app, window, doc, docker, result, wait, trace):
    from . import host

    dpi, w, h = doc.xRes(), doc.width(), doc.height()
    # 1. Junction choices.
    docker.refresh()
    docker.base.setChecked(False)
    docker.ink.setCurrentText(job["ink"])
    trace(job, "vectorize")
    result["vectorized_strokes"] = docker.vectorize()
    markers = docker.junction_editor.layer
    result["markers_layer"] = markers.name() if markers else None
    result["marker_names"] = [s.name() for s in markers.shapes()] if markers else []
    centerlines = host.find_node(doc, job["ink"] + " centerlines")
    result["centerlines_before"] = centerlines.toSvg()
    k = 72.0 / dpi
    _show_only(doc, (job["ink"], centerlines.name(), markers.name() if markers else ""))
    host.find_node(doc, job["ink"]).setOpacity(70)  # the line art faint under its centerlines
    wait(1200)
    _shot(window, job["junctions_before_screenshot"])
    applied = True
    for n, guide in enumerate(job["guides"]):  # [[x, y], …] px, drawn one after the other
        d = "M%.3f %.3f" % (guide[0][0] * k, guide[0][1] * k) + "".join("L%.3f %.3f" % (x * k, y * k) for x, y in guide[1:])
        svg = ('<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g"><path fill="none" stroke="#00a0ff" '
               'stroke-width="%.3f" d="%s"/></svg>' % (w * k, h * k, w * k, h * k, 2 * k, d))
        trace(job, "guide %d" % n)
        markers.addShapesFromSvg(svg)
        applied = _wait_for(wait, lambda: len(docker.junction_editor.timings) > n) and applied
        trace(job, "status: " + docker.status.text() + " | shapes: " + ", ".join(s.name() for s in markers.shapes()))
    result["guide_applied"] = applied
    result["guide_status"] = docker.status.text()
    result["guide_results"] = docker.junction_editor.session.history
    result["guide_ms"] = docker.junction_editor.timings
    result["marker_names_after"] = [s.name() for s in markers.shapes()]
    result["centerlines_after"] = centerlines.toSvg()
    result["edited_after"] = [j["index"] for j in docker.junction_editor.session.junctions() if j["edited"]]
    wait(1200)  # vector layers rasterize asynchronously
    _shot(window, job["junctions_screenshot"])

    # 2. Smart Scribbles with named scribble layers (a group).
    docker.refresh()
    docker.sketch.setCurrentText(job["sketch"])
    docker.scribbles.setCurrentText(job["named_scribbles"])
    docker.masks.setChecked(False)
    trace(job, "segment named")
    segmented = docker.smart_scribbles()
    result["named_labels"] = sorted((layer.name, layer.strokes) for layer in segmented.layers) if segmented else None
    result["named_unlabelled"] = segmented.unlabelled if segmented else None

    # 3. Live Smart Scribbles.
    docker.refresh()
    docker.sketch.setCurrentText(job["sketch"])
    docker.scribbles.setCurrentText(job["live_scribbles"])
    live_layer = host.find_node(doc, job["live_scribbles"])
    trace(job, "live on")
    docker.live_scribbles.check.setChecked(True)
    updates = []

    def group_counts(hidden=False):
        """(layer, strokes, shapes) per label layer: a live label layer draws its strokes as subpaths of few
        shapes. Shapes an update replaced are hidden until the next idle poll removes them: counted only
        when `hidden`."""
        import toonalgo

        group = docker.live_scribbles.group
        if group is None:
            return []
        return sorted((c.name(), len(toonalgo.Graph.from_svg(c.toSvg(), dpi)), len([s for s in c.shapes() if hidden or s.visible()]))
                      for c in group.childNodes())

    updates.append(group_counts())
    active = []  # the active layer after each update: still the scribble layer
    doc.setActiveNode(live_layer)
    for n, scribble in enumerate(job["scribbles"]):
        before = len(docker.live_scribbles.timings)
        k_pts = " ".join("%s%.3f %.3f" % ("M" if i == 0 else "L", x * k, y * k) for i, (x, y) in enumerate(scribble["points"]))
        live_layer.addShapesFromSvg('<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g"><path fill="none" '
                                    'stroke="%s" stroke-width="%.3f" d="%s"/></svg>' % (w * k, h * k, w * k, h * k, scribble["color"], 3 * k, k_pts))
        trace(job, "scribble %d" % n)
        _wait_for(wait, lambda: len(docker.live_scribbles.timings) > before)
        wait(300)
        updates.append(group_counts())
        active.append(doc.activeNode().name() if doc.activeNode() else "")
    result["live_updates"] = updates
    result["live_active"] = active
    result["live_ms"] = docker.live_scribbles.timings
    result["live_group"] = docker.live_scribbles.group.name() if docker.live_scribbles.group else None
    result["live_status"] = docker.status.text()
    _show_only(doc, (job["sketch"], job["live_scribbles"], result["live_group"] or ""))
    host.find_node(doc, job["sketch"]).setOpacity(60)
    wait(1200)
    _shot(window, job["live_screenshot"])
    docker.live_scribbles.check.setChecked(False)

    # 4. Live on a dense sketch (about 20,000 segments): the response time with Krita's layers.
    if job.get("big_sketch"):
        docker.refresh()
        docker.sketch.setCurrentText(job["big_sketch"])
        docker.scribbles.setCurrentText(job["big_scribbles"])
        big_layer = host.find_node(doc, job["big_scribbles"])
        trace(job, "big live on")
        docker.live_scribbles.timings = []
        docker.live_scribbles.check.setChecked(True)
        result["big_segments"] = docker.live_scribbles.live.solver.segment_count if docker.live_scribbles.live else 0
        big_updates = []
        for n, scribble in enumerate(job["scribbles"]):
            before = len(docker.live_scribbles.timings)
            k_pts = " ".join("%s%.3f %.3f" % ("M" if i == 0 else "L", x * k, y * k) for i, (x, y) in enumerate(scribble["points"]))
            big_layer.addShapesFromSvg('<svg xmlns="http://www.w3.org/2000/svg" width="%gpt" height="%gpt" viewBox="0 0 %g %g"><path fill="none" '
                                       'stroke="%s" stroke-width="%.3f" d="%s"/></svg>' % (w * k, h * k, w * k, h * k, scribble["color"], 3 * k, k_pts))
            _wait_for(wait, lambda: len(docker.live_scribbles.timings) > before, ms=20000)
            big_updates.append(group_counts())
        result["big_updates"] = big_updates
        result["big_ms"] = docker.live_scribbles.timings
        looks = []
        for _ in range(5):  # polls with nothing changed
            docker.live_scribbles.poll()
            looks.append(docker.live_scribbles.last_look_ms)
        result["big_idle_poll_ms"] = looks
        start = time.perf_counter()  # what the update no longer does: a full refresh of the projection
        doc.refreshProjection()
        result["big_refresh_ms"] = 1000.0 * (time.perf_counter() - start)
        docker.live_scribbles.check.setChecked(False)
        result["big_cleanups"] = docker.live_scribbles.cleanups
        result["big_after_stop"] = group_counts(hidden=True)  # no hidden shape left behind
    result["ok_interactive"] = bool(applied and segmented is not None and len(updates) == len(job["scribbles"]) + 1)
    trace(job, "interactive done " + json.dumps(result["guide_ms"]) + " " + json.dumps(result["live_ms"]))
    return result["ok_interactive"]


def reload_junctions(job, app, window, doc, docker, result, wait, trace):
    """The saved document closed and opened again; Vectorize on the same line art brings the junction
    choices back from the file beside it, into the centerlines layer saved with the document."""
    import os

    from . import host

    path = doc.fileName()
    result["junctions_file"] = path + "." + job["ink"] + ".toonalgo-junctions.json"
    result["junctions_file_saved"] = os.path.exists(result["junctions_file"])
    docker.junction_editor.finish()  # removes the marker layer and refreshes the projection
    doc.waitForDone()
    # Reopened as a copy of the saved file and its junction choices, the first document left open:
    # Document.close() right after the marker layer's removal hung in Krita 4 times in about 25 runs
    # (the trace's last step was "close"; 2026-12-17), and reading the file back is what is tested.
    import shutil

    from .junction_choices import junctions_path

    stem, ext = os.path.splitext(path)
    copy = stem + "-reopened" + ext
    shutil.copyfile(path, copy)
    if result["junctions_file_saved"]:
        shutil.copyfile(result["junctions_file"], junctions_path(copy, job["ink"]))
    trace(job, "reopen")
    again = app.openDocument(copy)
    trace(job, "view")
    window.addView(again)
    app.setActiveDocument(again)
    wait(1000)
    docker.refresh()
    docker.base.setChecked(False)
    docker.ink.setCurrentText(job["ink"])
    trace(job, "vectorize after reload")
    docker.vectorize()
    session = host.last_session(again)
    result["reload_restored"] = session.restored if session else -1
    result["reload_centerlines"] = host.find_node(again, job["ink"] + " centerlines").toSvg()
    result["reload_layers"] = [p for p, _ in host.all_nodes(again)]
    markers = docker.junction_editor.layer
    result["reload_marker_names"] = [s.name() for s in markers.shapes()] if markers else []
    result["reload_edited"] = [j["index"] for j in session.junctions() if j["edited"]] if session else []
    return session is not None
