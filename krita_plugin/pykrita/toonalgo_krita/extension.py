"""Actions in Tools > Scripts (shortcuts configurable; defaults in toonalgo_krita.action): each runs the
docker's tool with the docker's current choices."""
from krita import Extension, Krita


def _docker():
    for d in Krita.instance().dockers():
        if d.objectName() == "toonalgo_docker":
            d.show()
            d.raise_()
            d.refresh()
            return d
    return None


class ToonAlgoExtension(Extension):
    ACTIONS = (
        ("toonalgo_smart_scribbles", "ToonAlgo: Smart Scribbles", "smart_scribbles"),
        ("toonalgo_vectorize", "ToonAlgo: Vectorize Line Art", "vectorize"),
        ("toonalgo_inbetween", "ToonAlgo: Inbetween Keys", "inbetween"),
        ("toonalgo_denoise", "ToonAlgo: Denoise Animation", "denoise"),
        ("toonalgo_edit_inbetweens", "ToonAlgo: Edit Inbetweens", "edit_inbetweens"),
        ("toonalgo_apply_guide", "ToonAlgo: Apply Guide Stroke", "apply_guide"),
        ("toonalgo_undo_guide", "ToonAlgo: Undo Last Guide Apply", "undo_guide"),
        ("toonalgo_junction_guides", "ToonAlgo: Apply Junction Guides", "apply_junction_guides"),
        ("toonalgo_live_scribbles", "ToonAlgo: Live Smart Scribbles", "toggle_live_scribbles"),
    )

    def setup(self):
        pass

    def createActions(self, window):
        for ident, text, method in self.ACTIONS:
            action = window.createAction(ident, text, "tools/scripts")
            action.triggered.connect(lambda checked=False, m=method: self._run(m))

    def _run(self, method):
        docker = _docker()
        if docker is not None:
            getattr(docker, method)()
