"""Reading and writing Krita layers for the tools (libkis, Krita 5.1.5)."""
import os

from krita import Krita

import toonalgo

from . import logic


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


def unique_name(doc, base):
    names = {node.name() for _, node in all_nodes(doc)}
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


def add_vector_layer(doc, parent, name, svg, above=None):
    layer = doc.createVectorLayer(unique_name(doc, name))
    parent.addChildNode(layer, above)
    layer.addShapesFromSvg(svg)
    return layer


def add_paint_layer(doc, parent, name, bgra, above=None):
    layer = doc.createNode(unique_name(doc, name), "paintlayer")
    parent.addChildNode(layer, above)
    layer.setPixelData(logic.from_bgra8(bgra, layer.colorDepth()), 0, 0, doc.width(), doc.height())
    return layer


def scribbles_of(doc, node):
    """A vector layer's strokes (their colours are labels) or a paint layer's painted colours."""
    if node.type() == "vectorlayer":
        g = toonalgo.Graph.from_svg(node.toSvg(), doc.xRes())
        g.width, g.height = doc.width(), doc.height()
        return g
    if node.type() == "paintlayer":
        return logic.scribbles_from_pixels(pixels(doc, node), doc.width(), doc.height())
    raise ValueError("scribbles come from a vector or a paint layer, not a %s" % node.type())


def run_smart_scribbles(doc, sketch_name, scribbles_name, local, masks, progress):
    sketch = find_node(doc, sketch_name)
    if sketch.type() != "vectorlayer":
        raise ValueError("'%s' is not a vector layer: Smart Scribbles segments vector strokes" % sketch_name)
    scribbles = scribbles_of(doc, find_node(doc, scribbles_name))
    result = logic.smart_scribbles(sketch.toSvg(), scribbles, doc.width(), doc.height(), doc.xRes(),
                                   "local" if local else "global", masks, progress)
    group = add_group_above(doc, sketch, sketch.name() + " labels")
    for layer in result.layers:  # the original layer is never changed
        add_vector_layer(doc, group, layer.name or layer.label, layer.svg)
        if layer.mask is not None:
            add_paint_layer(doc, group, (layer.name or layer.label) + " area", layer.mask)
    doc.refreshProjection()
    return result


def run_vectorize(doc, layer_name, base, progress):
    node = find_node(doc, layer_name)
    if node.type() != "paintlayer":
        raise ValueError("'%s' is not a paint layer: Vectorize reads line-art pixels" % layer_name)
    svg, count = logic.vectorize_pixels(pixels(doc, node), doc.width(), doc.height(), doc.xRes(), base, progress)
    add_vector_layer(doc, node.parentNode(), node.name() + " centerlines", svg, node)
    doc.refreshProjection()
    return count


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
        toonalgo.add_animated_layer(blank_path, built_path, layer_name, frames)
        built = app.openDocument(built_path)
        if built is None:
            raise ValueError("Krita could not open the frames it was given (%s)" % built_path)
        try:
            built.waitForDone()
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
    doc.waitForDone()
    doc.refreshProjection()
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
