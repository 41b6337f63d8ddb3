"""The plugin's logic with the toonalgo module and no Krita (run by ctest: test_krita_logic).

Layer data goes in as Krita hands it over (SVG in points, BGRA bytes) and must come out as layers Krita
can take (SVG in points, BGRA bytes)."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pykrita", "toonalgo_krita"))

import toonalgo  # noqa: E402
import logic  # noqa: E402

W, H, DPI = 200, 160, 300.0


def sketch_svg():
    """Two groups of four strokes, as a Krita vector layer (points at 300 dpi)."""
    g = toonalgo.Graph(W, H)
    for k in range(4):
        g.add_stroke([(20 + 4 * k, 20), (22 + 4 * k, 140)], 2)
        g.add_stroke([(160 + 4 * k, 20), (158 + 4 * k, 140)], 2)
    return g.to_krita_svg(W, H, DPI)


def painted(rects):
    """BGRA pixels with filled rectangles (x0, y0, x1, y1, (b, g, r))."""
    px = bytearray(W * H * 4)
    for x0, y0, x1, y1, (b, g, r) in rects:
        for y in range(y0, y1):
            for x in range(x0, x1):
                px[4 * (y * W + x):4 * (y * W + x) + 4] = bytes((b, g, r, 255))
    return bytes(px)


class LogicTest(unittest.TestCase):
    def test_vector_scribbles_split_the_sketch_by_colour(self):
        scribbles = toonalgo.Graph(W, H)
        scribbles.add_stroke([(27, 30), (29, 130)], 3, "#ff0000")
        scribbles.add_stroke([(166, 30), (164, 130)], 3, "#0000ff")
        result = logic.smart_scribbles(sketch_svg(), scribbles, W, H, DPI, masks=True)
        by_label = {layer.label: layer for layer in result.layers}
        self.assertEqual(sorted(by_label), ["#0000ff", "#ff0000"])
        self.assertEqual(by_label["#ff0000"].strokes, 4)
        self.assertEqual(by_label["#0000ff"].strokes, 4)
        self.assertEqual(result.unlabelled, 0)
        self.assertEqual(sorted(layer.name for layer in result.layers), ["blue", "red"])  # layer names: common colour names
        # The layer's shapes read back at the document's resolution lie on the left.
        left = toonalgo.Graph.from_svg(by_label["#ff0000"].svg, DPI)
        self.assertTrue(all(s.points[0][0] < 100 for s in left.strokes))
        self.assertTrue(all(s.color == "#ff0000" for s in left.strokes))
        # The area mask is red where the left group encloses paper, transparent on the right.
        mask = by_label["#ff0000"].mask
        self.assertEqual(len(mask), W * H * 4)
        inside = 4 * (80 * W + 25)
        self.assertEqual(tuple(mask[inside:inside + 4]), (0, 0, 255, 255))
        right = 4 * (80 * W + 165)
        self.assertEqual(mask[right + 3], 0)

    def test_painted_scribbles_become_labelled_centerlines(self):
        px = painted([(25, 30, 31, 130, (0, 0, 255)), (162, 30, 168, 130, (255, 0, 0))])
        scribbles = logic.scribbles_from_pixels(px, W, H)
        colours = sorted({s.color for s in scribbles.strokes})
        self.assertEqual(colours, ["#0000ff", "#ff0000"])
        result = logic.smart_scribbles(sketch_svg(), scribbles, W, H, DPI)
        self.assertEqual(sorted(layer.strokes for layer in result.layers), [4, 4])

    def test_vectorize_a_paint_layer(self):
        px = painted([(20, 28, 180, 33, (0, 0, 0)), (98, 30, 103, 130, (0, 0, 0))])  # a T, black on transparent
        svg, count = logic.vectorize_pixels(px, W, H, DPI)
        self.assertEqual(count, 3)
        g = toonalgo.Graph.from_svg(svg, DPI)
        self.assertEqual(len(g), 3)
        xs = [p[0] for s in g.strokes for p in s.points]
        self.assertLess(min(xs), 30)
        self.assertGreater(max(xs), 170)

    def test_inbetween_keys_fill_the_gap(self):
        a = painted([(60, 70, 100, 75, (0, 0, 0))])  # a dash moving right by 40 px
        b = painted([(100, 70, 140, 75, (0, 0, 0))])
        frames = logic.inbetween_keys({0: a, 4: b}, W, H)
        self.assertEqual(sorted(frames), [1, 2, 3])
        # The middle inbetween's ink sits half way: centred on x = 100.
        mid = frames[2]
        xs = [(i // 4) % W for i in range(0, len(mid), 4) if mid[i + 3] > 128]
        self.assertTrue(xs)
        self.assertLess(abs(sum(xs) / len(xs) - 100), 3)
        # Drawn with the keys' pixels (the default): the dash keeps its painted length and colour; as
        # lines it is redrawn in black.
        self.assertLess(abs((max(xs) - min(xs)) - 40), 4)
        lines = logic.inbetween_keys({0: a, 4: b}, W, H, texture=False)[2]
        self.assertTrue(any(lines[i + 3] > 128 for i in range(0, len(lines), 4)))

    def test_inbetweens_keep_the_keys_colour(self):
        red = (40, 40, 220)  # BGR
        a = painted([(60, 70, 100, 76, red)])
        b = painted([(100, 70, 140, 76, red)])
        mid = logic.inbetween_keys({0: a, 2: b}, W, H)[1]
        inked = [i for i in range(0, len(mid), 4) if mid[i + 3] > 200]
        self.assertTrue(inked)
        reds = sum(1 for i in inked if mid[i + 2] > 150 and mid[i] < 100)
        self.assertGreater(reds / len(inked), 0.9)

    def test_denoised_frames_keep_their_own_pixels(self):
        """Denoise of painted frames (a red dash moving 5 px a frame, re-drawn 1-2 px up or down): the
        rebuilt frames are drawn with their own pixels along the denoised strokes (the default), so the
        dash stays red and keeps its painted length; as lines (texture=False) it is redrawn in black."""
        red = (40, 40, 220)  # BGR
        wobble = [0, 2, -1, 1, 0]
        frames = {k: painted([(60 + 5 * k, 70 + wobble[k], 100 + 5 * k, 76 + wobble[k], red)]) for k in range(5)}
        out = logic.denoise_frames(frames, W, H)
        self.assertEqual(sorted(out), list(range(5)))
        for k in (1, 2, 3):
            f = out[k]
            inked = [i for i in range(0, len(f), 4) if f[i + 3] > 200]
            self.assertTrue(inked)
            reds = sum(1 for i in inked if f[i + 2] > 150 and f[i] < 100)
            self.assertGreater(reds / len(inked), 0.9)
            xs = [(i // 4) % W for i in inked]
            self.assertLess(abs((max(xs) - min(xs)) - 40), 5)
        lines = logic.denoise_frames(frames, W, H, texture=False)[2]
        dark = [i for i in range(0, len(lines), 4) if lines[i + 3] > 200]
        self.assertTrue(dark)
        self.assertLess(sum(1 for i in dark if lines[i + 2] > 150 and lines[i] < 100) / len(dark), 0.1)

    def test_animated_layer_is_written_into_a_krita_document(self):
        """The plugin's route to new keyframes: a copy of a Krita-saved document with the frames as a
        layer of one keyframe per time, laid out as Krita saves them."""
        import tempfile
        import xml.etree.ElementTree as ET
        import zipfile
        source = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data", "krita", "tee.kra")
        with zipfile.ZipFile(source) as z:
            image = ET.fromstring(z.read("maindoc.xml")).find("{*}IMAGE")
        w, h = int(image.get("width")), int(image.get("height"))
        frame = bytes(w * h * 4)
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out.kra")
            toonalgo.add_animated_layer(source, out, "Moves", {0: frame, 3: frame, 7: frame})
            with open(source, "rb") as f, zipfile.ZipFile(out) as z:
                self.assertEqual(z.namelist()[0], "mimetype")
                layers = ET.fromstring(z.read("maindoc.xml")).find("{*}IMAGE").find("{*}layers")
                top = layers[0]
                self.assertEqual((top.get("name"), top.get("nodetype")), ("Moves", "paintlayer"))
                keys = [n for n in z.namelist() if n.endswith(top.get("keyframes"))]
                self.assertEqual(len(keys), 1)
                times = [int(k.get("time")) for k in ET.fromstring(z.read(keys[0])).findall(".//{*}keyframe")]
                self.assertEqual(times, [0, 3, 7])
                self.assertEqual(len(layers), len(ET.fromstring(zipfile.ZipFile(f).read("maindoc.xml")).find("{*}IMAGE").find("{*}layers")) + 1)
            with self.assertRaises(toonalgo.Error):  # the frames must match the document's size
                toonalgo.add_animated_layer(source, out, "Bad", {0: b"\x00" * 16})
            with self.assertRaises(toonalgo.Error):
                toonalgo.add_animated_layer(source, out, "None", {})

    def test_sixteen_bit_layers_convert_both_ways(self):
        """Krita hands 16-bit RGBA layers over as little-endian channels: 8-bit in is the high byte,
        8-bit out repeats the byte (255 → 0xffff, 128 → 0x8080)."""
        sixteen = bytes([0x34, 0x12, 0xff, 0xff, 0x80, 0x80, 0x00, 0xff])
        self.assertEqual(logic.to_bgra8(sixteen, "U16"), bytes([0x12, 0xff, 0x80, 0xff]))
        self.assertEqual(logic.from_bgra8(bytes([0, 128, 255, 255]), "U16"), bytes([0, 0, 128, 128, 255, 255, 255, 255]))
        eight = painted([(20, 28, 180, 33, (0, 0, 0))])
        self.assertEqual(logic.to_bgra8(logic.from_bgra8(eight, "U16"), "U16"), eight)
        self.assertEqual(logic.to_bgra8(eight, "U8"), eight)
        # A 16-bit layer's line art vectorizes like the 8-bit one.
        svg8, n8 = logic.vectorize_pixels(eight, W, H, DPI)
        svg16, n16 = logic.vectorize_pixels(logic.to_bgra8(logic.from_bgra8(eight, "U16"), "U16"), W, H, DPI)
        self.assertEqual((svg16, n16), (svg8, n8))
        with self.assertRaises(ValueError):
            logic.to_bgra8(sixteen, "F16")

    def test_errors_are_clear(self):
        with self.assertRaises(ValueError):
            logic.scribbles_from_pixels(b"\x00" * 10, W, H)
        with self.assertRaises(ValueError):
            logic.smart_scribbles(toonalgo.Graph(W, H).to_krita_svg(W, H, DPI), toonalgo.Graph(W, H), W, H, DPI)
        with self.assertRaises(toonalgo.Error):
            toonalgo.segment(toonalgo.Graph(W, H), toonalgo.Graph(W, H), "sideways")
        with self.assertRaises(toonalgo.Error):
            toonalgo.segment(toonalgo.Graph(W, H), toonalgo.Graph(W, H), "global", parameters={"no_such_parameter": 1.0})
        self.assertIn("lambda", toonalgo.scribble_parameters())
        with self.assertRaises(toonalgo.Error):
            toonalgo.vectorize(b"\x00" * (W * H * 4), W, H, supersample=3)
        with self.assertRaises(toonalgo.Cancelled):
            logic.vectorize_pixels(painted([(20, 28, 180, 33, (0, 0, 0))]), W, H, DPI, progress=lambda f, s: False)


if __name__ == "__main__":
    unittest.main()
