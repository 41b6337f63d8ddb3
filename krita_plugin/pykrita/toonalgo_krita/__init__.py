"""ToonAlgo for Krita 5: Smart Scribbles, Vectorize line art, Inbetween and Denoise (Tools > Scripts and
the ToonAlgo docker). The work is done by the `toonalgo` module (C++ core) installed beside this file."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # the toonalgo module lives here

from krita import DockWidgetFactory, DockWidgetFactoryBase, Krita  # noqa: E402

from .docker import ToonAlgoDocker  # noqa: E402
from .extension import ToonAlgoExtension  # noqa: E402

app = Krita.instance()
app.addExtension(ToonAlgoExtension(app))
app.addDockWidgetFactory(DockWidgetFactory("toonalgo_docker", DockWidgetFactoryBase.DockRight, ToonAlgoDocker))

if os.environ.get("TOONALGO_KRITA_SELFTEST"):
    from . import selftest  # noqa: E402

    selftest.arm(os.environ["TOONALGO_KRITA_SELFTEST"])
if os.environ.get("TOONALGO_KRITA_EDIT_SELFTEST"):  # the inbetween-editing integration test
    from . import selftest_editing  # noqa: E402

    selftest_editing.arm(os.environ["TOONALGO_KRITA_EDIT_SELFTEST"])
