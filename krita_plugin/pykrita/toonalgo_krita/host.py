"""Reading and writing Krita layers for the tools (libkis, Krita 5.1.5)."""
import os
import time

from krita import Krita
from PyQt5.QtWidgets import QApplication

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
    w, h = doc.width(), doc.height()
    data = node.pixelDataAtTime(0, 0, w, h, time) if time is not None else node.pixelData(0, 0, w, h)
    if node.colorDepth() != "U8" or node.colorModel() != "RGBA":
        raise ValueError("layer '%s' is %s/%s: only 8-bit RGBA paint layers are supported" % (node.name(), node.colorModel(), node.colorDepth()))
    return bytes(data)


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
    layer.setPixelData(bgra, 0, 0, doc.width(), doc.height())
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
        add_vector_layer(doc, group, layer.label, layer.svg)
        if layer.mask is not None:
            add_paint_layer(doc, group, layer.label + " area", layer.mask)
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
    """A new animated paint layer with one keyframe per frame (time → BGRA). Krita 5.1's Python API
    cannot add keyframes to a layer directly, and in the GUI its keyframe actions act on whatever layer
    the view has current; so the frames go through Document.importAnimation (one PNG per frame). Times
    with no frame of their own hold the previous one, as Krita shows them anyway."""
    import tempfile

    from PyQt5.QtGui import QImage

    times = sorted(frames)
    before = {node.uniqueId() for _, node in all_nodes(doc)}
    w, h = doc.width(), doc.height()
    with tempfile.TemporaryDirectory(prefix="toonalgo-") as tmp:
        paths = []
        current = frames[times[0]]
        for t in range(times[0], times[-1] + 1):
            current = frames.get(t, current)
            path = os.path.join(tmp, "frame%05d.png" % t)
            image = QImage(current, w, h, 4 * w, QImage.Format_ARGB32)  # BGRA bytes are ARGB32 words
            if not image.save(path):
                raise ValueError("could not write a temporary frame to %s" % tmp)
            paths.append(path)
        # Let Krita's views and timeline catch up with the layers added before: its timeline model can
        # crash when frames arrive while it is still updating.
        settle = time.time() + 0.5
        while time.time() < settle:
            QApplication.processEvents()
            time.sleep(0.01)
        trace("import %d frames from %d" % (len(paths), times[0]))
        if not doc.importAnimation(paths, times[0], 1):
            raise ValueError("Krita could not import the frames")
        doc.waitForDone()
        fresh = []
        for _ in range(500):  # the import may finish through the event loop: wait for the layer (≤ 5 s)
            QApplication.processEvents()
            fresh = [node for _, node in all_nodes(doc) if node.uniqueId() not in before and node.type() == "paintlayer"]
            if fresh:
                break
            time.sleep(0.01)
    if not fresh:
        raise ValueError("Krita did not create the animated layer")
    layer = fresh[0]
    layer.setName(unique_name(doc, name))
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
