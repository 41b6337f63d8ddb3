"""Reading and writing Krita layers for the tools (libkis, Krita 5.1.5)."""
import os

from krita import Krita

import toonalgo

from . import logic
from .junction_choices import JunctionSession, junctions_path, shape_document


def trace(stage):
    """Where long GUI work got to, for the integration test (TOONALGO_KRITA_TRACE=file)."""
    path = os.environ.get("TOONALGO_KRITA_TRACE")
    if path:
        with open(path, "a") as f:
            f.write(stage + "\n")


def all_nodes(doc):
    """Every layer, depth first from the top of the stack, with its path ("Group/Layer")."""
    out = []

    def walk(node, prefix):
        for child in reversed(node.childNodes()):  # libkis lists bottom first
            path = prefix + child.name()
            out.append((path, child))
            if child.type() == "grouplayer":
                walk(child, path + "/")

    walk(doc.rootNode(), "")
    return out


def find_node(doc, name):
    for path, node in all_nodes(doc):
        if path == name or node.name() == name:
            return node
    raise ValueError("no layer named '%s'" % name)


def layer_names(doc, kinds):
    return [path for path, node in all_nodes(doc) if node.type() in kinds]


def pixels(doc, node, time=None):
    """A paint layer's pixels as 8-bit BGRA bytes (8- and 16-bit RGBA layers)."""
    if node.colorModel() != "RGBA" or node.colorDepth() not in ("U8", "U16"):
        raise ValueError("layer '%s' is %s/%s: only 8- and 16-bit RGBA paint layers are supported" % (node.name(), node.colorModel(), node.colorDepth()))
    w, h = doc.width(), doc.height()
    data = node.pixelDataAtTime(0, 0, w, h, time) if time is not None else node.pixelData(0, 0, w, h)
    return logic.to_bgra8(data, node.colorDepth())


def unique_name(doc, base, within=None):
    """`base`, or "base 2", … : unique in the document, or among the children of `within` (a label group's
    layers keep the scribble layers' own names)."""
    names = {node.name() for node in within.childNodes()} if within is not None else {node.name() for _, node in all_nodes(doc)}
    if base not in names:
        return base
    k = 2
    while "%s %d" % (base, k) in names:
        k += 1
    return "%s %d" % (base, k)


def add_group_above(doc, source, name):
    group = doc.createGroupLayer(unique_name(doc, name))
    source.parentNode().addChildNode(group, source)
    return group


def add_vector_layer(doc, parent, name, svg, above=None, sibling_unique=False):
    layer = doc.createVectorLayer(unique_name(doc, name, parent if sibling_unique else None))
    parent.addChildNode(layer, above)
    layer.addShapesFromSvg(svg)
    return layer


def add_paint_layer(doc, parent, name, bgra, above=None, sibling_unique=False):
    layer = doc.createNode(unique_name(doc, name, parent if sibling_unique else None), "paintlayer")
    parent.addChildNode(layer, above)
    layer.setPixelData(logic.from_bgra8(bgra, layer.colorDepth()), 0, 0, doc.width(), doc.height())
    return layer


def shapes_of(doc, node):
    """A vector layer's shapes as (name, graph in px), in drawing order."""
    out = []
    for shape in node.shapes():
        g = toonalgo.Graph.from_svg(shape_document(shape.toSvg(), doc.width(), doc.height(), doc.xRes()), doc.xRes())
        out.append((shape.name(), g))
    return out


def scribbles_of(doc, node):
    """Scribbles: a vector layer's strokes or a paint layer's painted colours, or a group of such layers.
    Colours are labels; a name the artist gave (a child layer of the group, a shape) names its label."""
    w, h = doc.width(), doc.height()
    if node.type() == "vectorlayer":
        return logic.named_scribbles(shapes_of(doc, node), w, h)
    if node.type() == "paintlayer":
        return logic.scribbles_from_pixels(pixels(doc, node), w, h)
    if node.type() == "grouplayer":
        parts = [(child.name(), scribbles_of(doc, child)) for child in node.childNodes() if child.type() in ("vectorlayer", "paintlayer")]
        return logic.named_scribbles(parts, w, h)
    raise ValueError("scribbles come from a vector or a paint layer (or a group of them), not a %s" % node.type())


def replace_shapes(layer, svg):
    """A vector layer's shapes replaced by `svg` (needs a view, as addShapesFromSvg)."""
    for shape in layer.shapes():
        shape.remove()
    layer.addShapesFromSvg(svg)


def run_smart_scribbles(doc, sketch_name, scribbles_name, local, masks, progress):
    sketch = find_node(doc, sketch_name)
    if sketch.type() != "vectorlayer":
        raise ValueError("'%s' is not a vector layer: Smart Scribbles segments vector strokes" % sketch_name)
    scribbles = scribbles_of(doc, find_node(doc, scribbles_name))
    result = logic.smart_scribbles(sketch.toSvg(), scribbles, doc.width(), doc.height(), doc.xRes(),
                                   "local" if local else "global", masks, progress)
    group = add_group_above(doc, sketch, sketch.name() + " labels")
    for layer in result.layers:  # the original layer is never changed
        add_vector_layer(doc, group, layer.name or layer.label, layer.svg, sibling_unique=True)
        if layer.mask is not None:
            add_paint_layer(doc, group, (layer.name or layer.label) + " area", layer.mask, sibling_unique=True)
    doc.refreshProjection()
    return result


def run_vectorize(doc, layer_name, base, progress):
    node = find_node(doc, layer_name)
    if node.type() != "paintlayer":
        raise ValueError("'%s' is not a paint layer: Vectorize reads line-art pixels" % layer_name)
    bgra = pixels(doc, node)
    if base:
        svg, count = logic.vectorize_pixels(bgra, doc.width(), doc.height(), doc.xRes(), base, progress)
        add_vector_layer(doc, node.parentNode(), node.name() + " centerlines", svg, node)
        doc.refreshProjection()
        return count
    # Reverse drawing: the vectorization is kept, so junction guides can re-configure it (junction_choices).
    session = JunctionSession.from_pixels(bgra, doc.width(), doc.height(), doc.xRes(), progress)
    session.path = junctions_path(doc.fileName(), node.name()) if doc.fileName() else ""
    # Choices saved beside the document for this line art come back (a reload, or Vectorize again), into
    # the centerlines layer they were made on when it is still there.
    session.restored = session.restore(session.path) if session.path else 0
    existing = None
    if session.restored:
        existing = next((n for _, n in all_nodes(doc) if n.name() == node.name() + " centerlines" and n.type() == "vectorlayer"), None)
    if existing is not None:
        replace_shapes(existing, session.centerlines_svg())
        session.layer = existing
    else:
        session.layer = add_vector_layer(doc, node.parentNode(), node.name() + " centerlines", session.centerlines_svg(), node)
    session.source_node, session.doc = node, doc
    trace("vectorize: %d junction guide(s) restored from %s" % (session.restored, session.path or "(unsaved document)"))
    sessions.append(session)
    doc.refreshProjection()
    return session.stroke_count()


sessions = []  # JunctionSessions of Vectorize runs (reverse drawing), newest last; junction guides use them


def last_session(doc):
    for session in reversed(sessions):
        if session.doc == doc:
            return session
    return None


def keyframes_of(doc, node):
    times = [t for t in range(doc.fullClipRangeStartTime(), doc.fullClipRangeEndTime() + 1) if node.hasKeyframeAtTime(t)]
    return {t: pixels(doc, node, t) for t in times}


def write_animated_layer(doc, source, name, frames):
    """A new animated paint layer above `source` with one keyframe per frame (time → BGRA bytes).

    Krita 5.1's Python API cannot add keyframes, and Document.importAnimation crashes Krita's timeline
    model now and then (KisAnimTimelineFramesModel; about one run in two on a loaded machine). So the
    layer is built off-screen: an empty document that Krita saves (its colour profile and layout are
    Krita's own), the keyframes written into that file by the toonalgo module's .kra writer, the file
    opened without a view and its layer cloned into `doc` — one node insertion, as when the user
    duplicates an animated layer."""
    import tempfile
    import time as _t

    t0 = _t.perf_counter()
    app = Krita.instance()
    layer_name = unique_name(doc, name)
    with tempfile.TemporaryDirectory(prefix="toonalgo-") as tmp:
        blank_path, built_path = os.path.join(tmp, "blank.kra"), os.path.join(tmp, "frames.kra")
        blank = app.createDocument(doc.width(), doc.height(), "toonalgo frames", "RGBA", "U8", "", float(doc.resolution()))
        blank.setBatchmode(True)
        saved = blank.saveAs(blank_path)
        blank.close()
        if not saved:
            raise ValueError("Krita could not save a temporary document in %s" % tmp)
        trace("build %d frames" % len(frames))
        t1 = _t.perf_counter()
        toonalgo.add_animated_layer(blank_path, built_path, layer_name, frames)
        t2 = _t.perf_counter()
        built = app.openDocument(built_path)
        if built is None:
            raise ValueError("Krita could not open the frames it was given (%s)" % built_path)
        try:
            built.waitForDone()
            t3 = _t.perf_counter()
            made = built.nodeByName(layer_name)
            if made is None:
                raise ValueError("the frames document has no layer '%s'" % layer_name)
            layer = made.clone()
            source.parentNode().addChildNode(layer, source)
        finally:
            built.close()
    layer.setName(layer_name)
    last = max(frames)
    if doc.fullClipRangeEndTime() < last:
        doc.setFullClipRangeEndTime(last)
    t4 = _t.perf_counter()
    doc.waitForDone()
    doc.refreshProjection()
    trace("animated layer built off-screen: blank document %.3f s, keyframes written %.3f s, opened %.3f s, cloned in %.3f s, shown %.3f s" % (t1 - t0, t2 - t1, t3 - t2, t4 - t3, _t.perf_counter() - t4))
    trace("layer %s" % layer.name())
    return layer


def run_inbetween(doc, layer_name, progress):
    node = find_node(doc, layer_name)
    keys = keyframes_of(doc, node)
    trace("keys %s" % sorted(keys))
    frames = logic.inbetween_keys(keys, doc.width(), doc.height(), progress)
    trace("inbetweens %s" % sorted(frames))
    # As the command line does: the new layer holds the keys with their own pixels and the inbetweens.
    write_animated_layer(doc, node, node.name() + " inbetweens", {**keys, **frames})
    return len(frames)


def run_denoise(doc, layer_name, level, progress):
    node = find_node(doc, layer_name)
    frames = logic.denoise_frames(keyframes_of(doc, node), doc.width(), doc.height(), level, progress)
    write_animated_layer(doc, node, node.name() + " denoised", frames)
    return len(frames)
