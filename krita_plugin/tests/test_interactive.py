"""The docker's interactive tools without Krita (run by ctest: test_krita_interactive): junction choices
by guide stroke on a vectorized cross, live Smart Scribbles re-solving on a kept precompute, and label
layers named after the scribbles' names."""
import os
import re
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "pykrita", "toonalgo_krita"))

import toonalgo  # noqa: E402
import junction_choices  # noqa: E402
import live_scribbles  # noqa: E402
import logic  # noqa: E402
from test_logic import sketch_svg  # noqa: E402  (two groups of four strokes, W × H at DPI)

W, H, DPI = 200, 160, 300.0
PT = 72.0 / DPI  # px → points


def cross_pixels():
    """A + of 6 px black lines on transparent paper: a bar at y = 80 and a post at x = 100."""
    px = bytearray(W * H * 4)
    for y in range(H):
        for x in range(W):
            if (77 <= y < 83 and 20 <= x < 180) or (97 <= x < 103 and 20 <= y < 140):
                px[4 * (y * W + x):4 * (y * W + x) + 4] = bytes((0, 0, 0, 255))
    return bytes(px)


def path_element(points, name="shape7", colour="#000000"):
    """A shape as Krita's Shape.toSvg() gives it: points, with a transform."""
    x0, y0 = points[0]
    d = "M0 0" + "".join("L%.3f %.3f" % ((x - x0) * PT, (y - y0) * PT) for x, y in points[1:])
    return ('<path id="%s" transform="translate(%.3f, %.3f)" fill="none" stroke="%s" stroke-width="1.2" d="%s"/>'
            % (name, x0 * PT, y0 * PT, colour, d))


def near(stroke_points, p, tol):
    return min((x - p[0]) ** 2 + (y - p[1]) ** 2 for x, y in stroke_points) <= tol * tol


class JunctionChoicesTest(unittest.TestCase):
    def test_a_guide_turning_at_the_cross_joins_post_and_bar(self):
        session = junction_choices.JunctionSession.from_pixels(cross_pixels(), W, H, DPI)
        junctions = session.junctions()
        self.assertEqual(len(junctions), 1)
        self.assertEqual(len(junctions[0]["entries"]), 4)
        self.assertEqual(len(junctions[0]["pairs"]), 2)  # post and bar straight through
        self.assertFalse(junctions[0]["edited"])
        before = [s.points for s in session.vectorization.graph.strokes]
        self.assertTrue(any(near(p, (100, 40), 1.5) and near(p, (100, 120), 1.5) for p in before))
        # The markers layer: a circle per junction and an entry dot per entry, named so they are told
        # apart from guides.
        self.assertEqual(session.markers_svg().count("<circle"), 1 + 4)
        self.assertIn('id="toonalgo-junction-0"', session.markers_svg())
        # The layer's shapes as Krita lists them: the markers, then the artist's guide down the post and
        # right along the bar.
        shapes = [("toonalgo-junction-0", '<circle id="toonalgo-junction-0" cx="24" cy="19.2" r="2" fill="none" stroke="#ff8c00"/>'),
                  ("shape7", path_element([(101, 40), (101, 79), (140, 81)]))]
        guides = junction_choices.guides_from_shapes(shapes, W, H, DPI)
        self.assertEqual(len(guides), 1)
        self.assertAlmostEqual(guides[0][0][0], 101, delta=0.01)
        self.assertAlmostEqual(guides[0][-1][1], 81, delta=0.01)
        results = session.apply(guides)
        self.assertEqual(len(results[0]["choices"]), 1)
        choice = results[0]["choices"][0]
        self.assertTrue(choice["sharp"])
        entries = junctions[0]["entries"]
        self.assertLess(entries[choice["from"]]["point"][1], 75)  # from the post's upper part …
        self.assertGreater(entries[choice["to"]]["point"][0], 105)  # … into the bar's right part
        after = [s.points for s in session.vectorization.graph.strokes]
        self.assertFalse(any(near(p, (100, 40), 1.5) and near(p, (100, 120), 1.5) for p in after))  # the post no longer runs through
        # A second guide pairs the other two (left bar into the lower post): two corners, one stroke each.
        second = session.apply([[(40, 79), (99, 81), (101, 130)]])
        self.assertTrue(second[0]["choices"][0]["sharp"])
        after = [s.points for s in session.vectorization.graph.strokes]
        self.assertTrue(any(near(p, (100, 40), 1.5) and near(p, (150, 80), 1.5) for p in after))
        self.assertTrue(any(near(p, (50, 80), 1.5) and near(p, (100, 120), 1.5) for p in after))
        self.assertTrue(session.junctions()[0]["edited"])
        self.assertIn(junction_choices.EDITED_COLOUR, session.markers_svg())
        self.assertIn("continues into", junction_choices.describe(results))
        # A guide far from the junction chooses nothing and says why; reset restores Algorithm 1.
        miss = session.apply([[(20, 150), (60, 150)]])
        self.assertEqual(miss[0]["choices"], [])
        self.assertIn("no ambiguous junction", junction_choices.describe(miss))
        session.vectorization.reset()
        self.assertFalse(session.junctions()[0]["edited"])
        self.assertEqual(len(session.vectorization.graph), len(before))


class JunctionChoicesFileTest(unittest.TestCase):
    def test_choices_saved_beside_the_document_come_back_on_the_same_line_art(self):
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:
            path = junction_choices.junctions_path(os.path.join(tmp, "doc.kra"), "Line/art")
            self.assertEqual(os.path.basename(path), "doc.kra.Line_art.toonalgo-junctions.json")
            session = junction_choices.JunctionSession.from_pixels(cross_pixels(), W, H, DPI)
            session.apply([[(101, 40), (101, 79), (140, 81)]])
            session.save(path)
            self.assertEqual([f for f in os.listdir(tmp)], [os.path.basename(path)])  # no temporary file left
            chosen = [s.points for s in session.vectorization.graph.strokes]
            # A reload: the same pixels vectorized again, the saved guide replayed, the same centerlines.
            again = junction_choices.JunctionSession.from_pixels(cross_pixels(), W, H, DPI)
            self.assertNotEqual([s.points for s in again.vectorization.graph.strokes], chosen)
            self.assertEqual(again.restore(path), 1)
            self.assertEqual([s.points for s in again.vectorization.graph.strokes], chosen)
            self.assertTrue(again.junctions()[0]["edited"])
            # Other line art (one pixel changed): its old choices do not apply.
            other = bytearray(cross_pixels())
            other[4 * (5 * W + 5) + 3] = 255
            changed = junction_choices.JunctionSession.from_pixels(bytes(other), W, H, DPI)
            self.assertEqual(changed.restore(path), 0)
            self.assertFalse(changed.junctions()[0]["edited"])
            self.assertEqual(changed.restore(os.path.join(tmp, "none.json")), 0)
            # A damaged file: a clear error, the file left as it was.
            with open(path, "w") as f:
                f.write("{not json")
            with self.assertRaises(ValueError):
                again.restore(path)
            with open(path) as f:
                self.assertEqual(f.read(), "{not json")


def subpaths(svg):
    """{shape id: [first point of each subpath (pt)]} of a label layer's SVG."""
    out = {}
    for name, d in re.findall(r'<path id="([^"]+)"[^>]* d="([^"]+)"', svg):
        out[name] = [tuple(float(v) for v in m) for m in re.findall(r"M([-\d.]+) ([-\d.]+)", d)]
    return out


class LiveScribblesTest(unittest.TestCase):
    def test_updates_follow_the_scribbles_on_one_precompute(self):
        live = live_scribbles.LiveSegmentation(sketch_svg(), W, H, DPI)
        solver = live.solver
        scribbles = toonalgo.Graph(W, H)
        scribbles.add_stroke([(27, 30), (29, 130)], 3, "#ff0000")
        first = live.update(scribbles)
        self.assertEqual([(layer.name, layer.strokes) for layer in first.layers], [("red", 8)])  # one scribble: every stroke is red
        # The shapes a host puts on the layer: one path (the sketch has one width) with a subpath per stroke.
        red = first.layers[0]
        self.assertTrue(red.changed)
        self.assertEqual(first.gone, [])
        shapes = subpaths(red.svg)
        self.assertEqual(list(shapes), [live_scribbles.PART_PREFIX + "0"])
        self.assertEqual(len(shapes[live_scribbles.PART_PREFIX + "0"]), 8)
        self.assertIn('stroke="#ff0000"', red.svg)
        self.assertIsNone(live.update(scribbles))  # nothing changed: no re-solve
        scribbles.add_stroke([(166, 30), (164, 130)], 3, "#0000ff")
        second = live.update(scribbles)
        self.assertEqual(sorted((layer.name, layer.strokes) for layer in second.layers), [("blue", 4), ("red", 4)])
        # The four right-hand strokes (x > 150 px) moved from red to blue; both layers changed.
        changes = {layer.name: layer for layer in second.layers}
        self.assertTrue(changes["red"].changed and changes["blue"].changed)
        blue_starts = subpaths(changes["blue"].svg)[live_scribbles.PART_PREFIX + "0"]
        red_starts = subpaths(changes["red"].svg)[live_scribbles.PART_PREFIX + "0"]
        self.assertTrue(all(x / PT > 150 for x, _ in blue_starts))
        self.assertTrue(all(x / PT < 50 for x, _ in red_starts))
        self.assertEqual(sorted(blue_starts + red_starts), sorted(shapes[live_scribbles.PART_PREFIX + "0"]))
        self.assertIn('stroke="#0000ff"', changes["blue"].svg)
        # A scribble that changes no stroke's label: nothing for the host to redraw.
        scribbles.add_stroke([(160, 40), (160, 120)], 3, "#0000ff")
        same = live.update(scribbles)
        self.assertEqual([layer.changed for layer in same.layers], [False, False])
        erased = toonalgo.Graph(W, H)  # the red scribbles erased
        erased.add_stroke([(166, 30), (164, 130)], 3, "#0000ff")
        third = live.update(erased)
        self.assertEqual([(layer.name, layer.strokes) for layer in third.layers], [("blue", 8)])
        self.assertEqual(third.gone, ["#ff0000"])  # the red layer goes
        self.assertTrue(third.layers[0].changed)
        self.assertIs(live.solver, solver)  # the precompute was kept
        self.assertGreater(live.solver.segment_count, 8)
        nothing = live.update(toonalgo.Graph(W, H))
        self.assertEqual((nothing.layers, nothing.gone), ([], ["#0000ff"]))

    def test_widths_share_a_shape_within_five_percent(self):
        g = toonalgo.Graph(W, H)
        for k, width in enumerate((2.0, 2.04, 2.0, 3.0, 8.0)):
            g.add_stroke([(20 + 10 * k, 20), (20 + 10 * k, 100)], width)
        svg = g.to_krita_label_svg([0, 1, 2, 3, 4], "#123456", W, H, DPI, "p")
        widths = [float(w) / PT for w in re.findall(r'stroke-width="([\d.]+)"', svg)]
        self.assertEqual(list(subpaths(svg)), ["p0", "p1", "p2"])  # thinnest first
        self.assertEqual([len(v) for v in subpaths(svg).values()], [3, 1, 1])
        self.assertAlmostEqual(widths[0], (2.0 + 2.04 + 2.0) / 3, delta=0.002)
        self.assertAlmostEqual(widths[2], 8.0, delta=0.002)
        self.assertEqual(g.labels, [""] * 5)
        self.assertIn("p0", g.to_krita_label_svg([2], "#123456", W, H, DPI, "p"))
        self.assertNotIn("<path", g.to_krita_label_svg([], "#123456", W, H, DPI, "p"))
        with self.assertRaises(toonalgo.Error):
            g.to_krita_label_svg([5], "#123456", W, H, DPI, "p")


class NamedScribblesTest(unittest.TestCase):
    def test_label_layers_take_the_names_the_artist_gave(self):
        hat, other = toonalgo.Graph(W, H), toonalgo.Graph(W, H)
        hat.add_stroke([(27, 30), (29, 130)], 3, "#ff0000")
        other.add_stroke([(166, 30), (164, 130)], 3, "#0000ff")
        scribbles = logic.named_scribbles([("Hat", hat), ("shape12", other)], W, H)
        self.assertEqual([s.label for s in scribbles.strokes], ["Hat", ""])  # "shape12" is Krita's, not a name
        result = logic.smart_scribbles(sketch_svg(), scribbles, W, H, DPI)
        self.assertEqual(sorted((layer.name, layer.strokes) for layer in result.layers), [("Hat", 4), ("blue", 4)])
        for generated in ("shape0", "path12", "", "ellipse3", "Group 2"):
            self.assertEqual(logic.given_name(generated), "")
        self.assertEqual(logic.given_name("Left leg"), "Left leg")


if __name__ == "__main__":
    unittest.main()
