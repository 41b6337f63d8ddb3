"""Drives the plugin inside real Krita for the integration test (tests/test_krita_plugin.cpp): with
TOONALGO_KRITA_SELFTEST=job.json set, once the main window exists, the document is opened in a view,
the docker's Smart Scribbles and Vectorize run on the named layers, screenshots are taken, the result
is saved, and Krita exits with status 0 (kritarunner-style exits would hide a Python exception)."""
import json
import os
import time
import traceback

from krita import Krita
from PyQt5.QtCore import QTimer
from PyQt5.QtWidgets import QApplication

_job = None


class _Finished(Exception):
    """A scenario ran to its end (the result is filled in)."""


def arm(path):
    global _job
    _job = path
    Krita.instance().notifier().windowCreated.connect(lambda: QTimer.singleShot(1500, _run))


def _wait(ms):
    timer = QTimer()
    timer.setSingleShot(True)
    timer.start(ms)
    while timer.isActive():
        QApplication.processEvents()


_started = time.perf_counter()


def _trace(job, stage):
    """A stage reached, with the seconds since the self-test started (where a slow run spent its time)."""
    if job.get("trace"):
        with open(job["trace"], "a") as f:
            f.write("%s [%.1f s]\n" % (stage, time.perf_counter() - _started))


def open_job_document(job, size=None):
    """The job's document in a shown main window, message boxes traced instead of waiting on a click
    (a failure must end the test), and the ToonAlgo docker shown. Returns (app, window, doc, docker)."""
    app = Krita.instance()
    window = app.activeWindow()
    doc = app.openDocument(job["document"])
    window.addView(doc)
    app.setActiveDocument(doc)
    window.qwindow().show()
    if size:
        window.qwindow().resize(*size)
    _wait(1000)
    from PyQt5.QtWidgets import QMessageBox

    QMessageBox.warning = lambda parent, title, text, *rest: _trace(job, "message: " + text)
    docker = next(d for d in app.dockers() if d.objectName() == "toonalgo_docker")
    docker.show()
    return app, window, doc, docker


def _run():
    result = {"ok": False}
    job = {}
    try:
        with open(_job) as f:
            job = json.load(f)
        app, window, doc, docker = open_job_document(job)
        docker.refresh()
        if job.get("scenario") == "interactive":  # junction choices, named and live scribbles
            from . import selftest_interactive

            ok = selftest_interactive.run(job, app, window, doc, docker, result, _wait, _trace)
            doc.setBatchmode(True)
            _trace(job, "save")
            result["saved"] = bool(doc.saveAs(job["output"]))
            doc.waitForDone()
            _trace(job, "saved")
            if job.get("reload_junctions"):
                ok = selftest_interactive.reload_junctions(job, app, window, doc, docker, result, _wait, _trace) and ok
            result["ok"] = ok and result["saved"]
            raise _Finished()
        docker.sketch.setCurrentText(job["sketch"])
        docker.scribbles.setCurrentText(job["scribbles"])
        docker.masks.setChecked(True)
        docker.ink.setCurrentText(job["ink"])
        _trace(job, "segment")
        segmented = docker.smart_scribbles()
        _trace(job, "vectorize")
        vectorized = docker.vectorize()
        inbetweens = None
        if job.get("animated"):
            docker.refresh()
            docker.animated.setCurrentText(job["animated"])
            _trace(job, "inbetween")
            inbetweens = docker.inbetween()
            _trace(job, "inbetween done")
            docker.refresh()
            docker.animated.setCurrentText(job["animated"])
            docker.level.setValue(1.0)
            result["denoised"] = docker.denoise()
            _trace(job, "denoise done")
        result["inbetweens"] = inbetweens
        _wait(1500)  # vector layers rasterize asynchronously
        docker.grab().save(job["docker_screenshot"])
        window.qwindow().grab().save(job["window_screenshot"])
        result["labels"] = [layer.label for layer in segmented.layers] if segmented else None
        result["vectorized_strokes"] = vectorized
        result["status"] = docker.status.text()
        _trace(job, "save")
        doc.setBatchmode(True)
        result["saved"] = bool(doc.saveAs(job["output"]))
        doc.waitForDone()
        result["ok"] = segmented is not None and vectorized is not None and result["saved"] and (not job.get("animated") or (inbetweens is not None and result.get("denoised") is not None))
    except _Finished:
        pass
    except Exception:
        result["error"] = traceback.format_exc()
    with open(job.get("result", _job + ".result.json"), "w") as f:
        json.dump(result, f, indent=1)
    os._exit(0 if result["ok"] else 1)
