"""Made tests/data/krita/anim.kra in real Krita 5.1.5: importAnimation needs a window, so this runs as a
throw-away Python plugin ("mk") under Xvfb; see ../README.md."""
import os

from krita import Krita
from PyQt5.QtCore import QTimer

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.environ.get("MAKE_ANIM_OUT", "/tmp/anim.kra")


def run():
    app = Krita.instance()
    doc = app.createDocument(200, 160, "anim", "RGBA", "U8", "", 72.0)
    window = app.activeWindow()
    window.addView(doc)
    app.setActiveDocument(doc)
    doc.importAnimation([os.path.join(HERE, "k0.png"), os.path.join(HERE, "k1.png")], 0, 4)  # keys at 0 and 4
    doc.waitForDone()
    doc.setBatchmode(True)
    doc.saveAs(OUT)
    doc.waitForDone()
    os._exit(0)


Krita.instance().notifier().windowCreated.connect(lambda: QTimer.singleShot(1500, run))
