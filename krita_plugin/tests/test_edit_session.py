"""Inbetween editing without Krita (run by ctest: test_krita_edit_session): the docker's editor on the
bundled arm keys — guides by mode, breakdown, timing, the edits file and its replay."""
import json
import os
import sys
import tempfile
import unittest

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "pykrita", "toonalgo_krita"))

import toonalgo  # noqa: E402
import edit_session  # noqa: E402

SAMPLES = os.path.join(here, "..", "..", "samples", "keys")


def arm(which):
    with open(os.path.join(SAMPLES, "arm_%s.json" % which)) as f:
        return toonalgo.Graph.from_json(f.read())


def stroke(graph, sid):
    return next(s for s in graph.strokes if s.id == sid)


def near(p, q, tol):
    return abs(p[0] - q[0]) <= tol and abs(p[1] - q[1]) <= tol


class EditSessionTest(unittest.TestCase):
    def setUp(self):
        self.editor = edit_session.InbetweenEditor({0: arm("a"), 8: arm("b")}, 600, 420, source="arm")

    def test_frames_and_intervals(self):
        e = self.editor
        self.assertEqual(e.all_times(), list(range(9)))
        self.assertEqual(e.inbetween_times(0), list(range(1, 8)))
        self.assertEqual(e.sessions[0].timing, [k / 8 for k in range(1, 8)])
        self.assertEqual(e.frame(0).to_json(), arm("a").to_json())
        self.assertEqual(len(e.frame(4)), 6)
        # The interval's frames rendered in one call are the frames rendered one by one.
        rendered = e.render_interval(0)
        self.assertEqual(sorted(rendered), list(range(1, 8)))
        for t, px in rendered.items():
            self.assertEqual(px, e.render(t), "frame %d" % t)

    def test_correspondence_guide_unmatches_and_the_stroke_holds(self):
        e = self.editor
        fore = stroke(arm("a"), 2).points
        before = stroke(e.frame(3), 2).points
        r = e.apply_guide("correspondence", [(x + 1, y - 1) for x, y in fore], 3)
        self.assertEqual(r["op"], "unmatch")
        self.assertTrue(r["applied"], r["detail"])
        self.assertEqual(e.edits, [dict(r["edit"], interval=0)])
        self.assertNotIn(2, [a for a, _, _ in e.sessions[0].matching()])
        # Unmatched: key A's stroke stays where key A drew it (until mid-time: then B's is held).
        held = [s for s in e.frame(3).strokes if near(s.points[0], fore[0], 1e-6) and near(s.points[-1], fore[-1], 1e-6)]
        self.assertTrue(held, "the unmatched forearm is not held at key A")
        self.assertFalse(near(before[0], fore[0], 1.0) and near(before[-1], fore[-1], 1.0))

    def test_breakdown_and_timing(self):
        e = self.editor
        a = stroke(arm("a"), 5).points  # the shoulder stroke, redrawn higher at frame 4
        raised = [(x, y - 30) for x, y in a]
        r = e.add_breakdown([(raised, 2.0)], 4)
        self.assertTrue(r["applied"], r)
        f = e.frame(4)
        self.assertTrue(any(near(s.points[0], raised[0], 1e-6) or near(s.points[-1], raised[0], 1e-6) for s in f.strokes))
        self.assertFalse(e.add_breakdown([(raised, 2.0)], 0)["applied"])  # on a key: refused
        r = e.set_ease(0, "inout")
        self.assertTrue(r["applied"])
        self.assertEqual(e.sessions[0].timing, [toonalgo.ease(k / 8, "inout") for k in range(1, 8)])
        self.assertEqual([x["op"] for x in e.edits], ["breakdown", "timing"])

    def test_edits_file_replays_to_the_same_frames(self):
        e = self.editor
        A, B = arm("a"), arm("b")
        e.apply_guide("correspondence", stroke(A, 2).points, 3)
        e.apply_guide("correspondence", [stroke(B, 11).points[6], (380, 200), stroke(A, 2).points[6]], 3)
        e.apply_guide("salient", [stroke(A, 0).points[6], stroke(B, 12).points[6]], 3)
        e.apply_guide("trajectory", [(432, 221), (455, 150), (400, 100), (342, 111)], 3)
        e.apply_guide("occlusion", [(205, 225), (192.5, 192.5), (180, 160)], 3)
        e.set_ease(0, "out")
        e.shapes_applied = 5
        self.assertEqual(len(e.edits), 6)
        with tempfile.TemporaryDirectory() as tmp:
            path = edit_session.edits_path(os.path.join(tmp, "doc.kra"))
            self.assertTrue(path.endswith("doc.kra.toonalgo-edits.json"))
            self.assertEqual(edit_session.edits_path("/x/doc.kra", "Arm A/b"), "/x/doc.kra.Arm A_b.toonalgo-edits.json")
            e.save(path)
            self.assertEqual(os.listdir(tmp), ["doc.kra.toonalgo-edits.json"])  # no temporary left behind
            saved = edit_session.InbetweenEditor.load(path)
            self.assertEqual(saved["format"], "toonalgo-edits")
            again = edit_session.InbetweenEditor({0: arm("a"), 8: arm("b")}, 600, 420, source="arm")
            results = again.replay(saved)
            self.assertEqual(len(results), 6)
            self.assertTrue(all(r["applied"] for r in results))
            self.assertEqual(again.shapes_applied, 5)
            for t in range(9):
                self.assertEqual(again.frame(t).to_json(), e.frame(t).to_json(), "frame %d" % t)
            # Keys elsewhere: refused with a message, not applied to the wrong frames.
            other = edit_session.InbetweenEditor({0: arm("a"), 4: arm("b")}, 600, 420)
            with self.assertRaises(ValueError):
                other.replay(saved)

    def test_undo_takes_back_one_apply_of_several_guides(self):
        e = self.editor
        A, B = arm("a"), arm("b")
        start = [e.frame(t).to_json() for t in range(9)]
        e.begin_step()  # one apply: unmatch the forearm
        e.apply_guide("correspondence", stroke(A, 2).points, 3)
        e.shapes_applied += 1
        e.end_step()
        after_one = [e.frame(t).to_json() for t in range(9)]
        self.assertNotEqual(after_one[3], start[3])
        e.begin_step()  # a second apply of two guides: a seed and an ease
        e.apply_guide("correspondence", [stroke(B, 11).points[6], (380, 200), stroke(A, 2).points[6]], 3)
        e.set_ease(0, "out")
        e.shapes_applied += 2
        e.end_step()
        e.begin_step()  # an apply that did nothing is no step
        e.end_step()
        self.assertEqual(len(e.steps), 2)
        step = e.undo()  # both guides of the second apply go, the first stays
        self.assertEqual((step["edits"], step["shapes"], step["shapes_end"], step["intervals"]), (1, 1, 3, [0]))
        self.assertEqual(len(e.edits), 1)
        self.assertEqual(e.shapes_applied, 1)
        self.assertEqual(e.sessions[0].timing, [k / 8 for k in range(1, 8)])
        self.assertEqual([e.frame(t).to_json() for t in range(9)], after_one)
        self.assertTrue(e.undo())
        self.assertEqual([e.frame(t).to_json() for t in range(9)], start)
        self.assertEqual(e.edits, [])
        self.assertEqual(e.undo(), {})  # nothing left to undo
        # The steps are kept in the edits file: a reload can still undo.
        e.begin_step()
        e.apply_guide("correspondence", stroke(A, 2).points, 3)
        e.end_step()
        again = edit_session.InbetweenEditor({0: arm("a"), 8: arm("b")}, 600, 420, source="arm")
        again.replay(json.loads(json.dumps(e.document())))
        self.assertEqual(len(again.steps), 1)
        again.undo()
        self.assertEqual([again.frame(t).to_json() for t in range(9)], start)

    def test_onion_skin(self):
        e = self.editor
        g = e.onion(4)
        colours = [s.color for s in g.strokes]
        self.assertEqual(colours.count(edit_session.KEY_A_COLOUR), 6)
        self.assertEqual(colours.count(edit_session.KEY_B_COLOUR), 6)
        self.assertEqual(colours.count(edit_session.INK), len(e.frame(4)))
        self.assertEqual(len(e.onion(0)), 12)  # on a key: the two keys only

    def test_bad_guides(self):
        e = self.editor
        with self.assertRaises(ValueError):
            e.apply_guide("breakdown", [(0, 0), (1, 1)], 4)
        with self.assertRaises(toonalgo.Error):
            e.apply_guide("trajectory", [(0, 0)], 4)
        r = e.apply_guide("trajectory", [(20, 400), (60, 410)], 4)
        self.assertFalse(r["applied"])
        self.assertEqual(e.edits, [])


if __name__ == "__main__":
    unittest.main()
