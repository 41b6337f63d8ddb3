"""Krita-style progress for long work: a modal progress dialog whose Cancel stops the core."""
from PyQt5.QtCore import Qt
from PyQt5.QtWidgets import QApplication, QMessageBox, QProgressDialog

import toonalgo


class Progress:
    def __init__(self, parent, title):
        self.dialog = QProgressDialog(title, "Cancel", 0, 1000, parent)
        self.dialog.setWindowTitle("ToonAlgo")
        self.dialog.setWindowModality(Qt.WindowModal)
        self.dialog.setMinimumDuration(300)
        self.dialog.setValue(0)

    def __call__(self, fraction, stage):
        self.dialog.setLabelText(stage)
        self.dialog.setValue(int(1000 * max(0.0, min(1.0, fraction))))
        QApplication.processEvents()
        return not self.dialog.wasCanceled()

    def close(self):
        self.dialog.reset()
        self.dialog.close()


def run_with_progress(parent, title, work):
    """Runs work(progress); a failure shows a message, not a traceback. Returns the result or None."""
    progress = Progress(parent, title)
    try:
        return work(progress)
    except toonalgo.Cancelled:
        return None
    except (toonalgo.Error, ValueError) as e:
        progress.close()
        QMessageBox.warning(parent, "ToonAlgo", "%s failed: %s" % (title, e))
        return None
    finally:
        progress.close()
