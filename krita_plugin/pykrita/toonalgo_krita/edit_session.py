"""Inbetween editing without Krita (issue 20): keys in, guide strokes by mode, edits out, frames out.

The keys are stroke graphs at frame times (an animated layer's keyframes, or two vector layers); each
pair of consecutive keys is a `toonalgo.Session` whose timing has one t per frame strictly between
them. Guides go to the interval holding the current frame. Every change is recorded in the one edits
format of `toonalgo inbetween --edits` (manuals/inbetweening.md), each entry with its "interval", so
the file this writes (DOC.kra.⟨layer⟩.toonalgo-edits.json) is also an edits file for the command
line, and a reload replays it through the same core. No algorithm is written here; krita_plugin/tests covers it.
"""
import json
import os
import tempfile
from typing import Dict, List, Sequence, Tuple

import toonalgo

GUIDE_MODES = ("correspondence", "salient", "trajectory", "occlusion")
MODES = GUIDE_MODES + ("breakdown", "timing")
EASES = ("linear", "in", "out", "inout")
KEY_A_COLOUR, KEY_B_COLOUR, INK = "#d62828", "#2a9d3a", "#000000"
FORMAT = "toonalgo-edits"

Points = Sequence[Tuple[float, float]]


def sidecar_path(document_path: str, layer: str, kind: str) -> str:
    """A plugin file beside the document: DOC.kra.⟨layer⟩.toonalgo-⟨kind⟩.json (the layer name made
    file-safe), DOC.kra.toonalgo-⟨kind⟩.json without a layer."""
    safe = "".join(c if c.isalnum() or c in "-_ " else "_" for c in layer).strip()
    return document_path + ("." + safe if safe else "") + ".toonalgo-%s.json" % kind


def edits_path(document_path: str, layer: str = "") -> str:
    """Where the edits of a document's layer live: beside it, DOC.kra.toonalgo-edits.json for the
    first layer edited, DOC.kra.⟨layer⟩.toonalgo-edits.json (name made file-safe) when given one."""
    return sidecar_path(document_path, layer, "edits")


def write_atomically(path: str, text: str) -> None:
    """A temporary file in the same folder, flushed, then renamed over `path`: never half a file."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".toonalgo-edits-", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def coloured(graph: "toonalgo.Graph", colour: str, into: "toonalgo.Graph") -> None:
    for s in graph.strokes:
        if len(s.points) >= 2:
            into.add_stroke(s.points, max(1.0, sum(s.width) / len(s.width)), colour, "", s.closed)


class InbetweenEditor:
    """Sessions between consecutive keys (time → graph), the edits made so far and the guides drawn."""

    def __init__(self, keys: Dict[int, "toonalgo.Graph"], width: int, height: int, source: str = ""):
        self.times = sorted(keys)
        if len(self.times) < 2:
            raise ValueError("inbetween editing needs two keys")
        self.keys, self.width, self.height, self.source = keys, width, height, source
        self.edits: List[dict] = []
        self.guides: List[dict] = []
        self.shapes_applied = 0  # a host's count of guide shapes already applied (kept in the file)
        self.steps: List[dict] = []  # per apply, the counts before it: what one undo goes back to
        self.sessions = self._fresh_sessions()

    def _fresh_sessions(self) -> list:
        sessions = []
        for a, b in zip(self.times, self.times[1:]):
            s = toonalgo.Session(self.keys[a], self.keys[b])
            s.set_timing(self.uniform(a, b))
            sessions.append(s)
        return sessions

    # Undo, one step per apply ------------------------------------------------------------------------
    def begin_step(self) -> None:
        """Marks the start of one apply (any number of guides): undo() goes back to here."""
        self.steps.append({"edits": len(self.edits), "guides": len(self.guides), "shapes": self.shapes_applied})

    def end_step(self) -> None:
        """Ends the step begun last; a step that made no edit is dropped (undo skips it)."""
        if self.steps and self.steps[-1]["edits"] == len(self.edits):
            self.steps.pop()
        elif self.steps:
            self.steps[-1]["shapes_end"] = self.shapes_applied  # the host's guide shapes this step applied

    def undo(self) -> dict:
        """The last step's edits taken back: the sessions rebuilt from the keys and the edits before it
        replayed (the core has no inverse of a CTA round). Returns that step ({} when there is none) and
        the intervals it touched under "intervals"."""
        if not self.steps:
            return {}
        step = self.steps.pop()
        undone = self.edits[step["edits"]:]
        self.edits, self.guides, self.shapes_applied = self.edits[:step["edits"]], self.guides[:step["guides"]], step["shapes"]
        self.sessions = self._fresh_sessions()
        for k, session in enumerate(self.sessions):
            session.apply_edits(self.edits, "", k)
        return dict(step, intervals=sorted({int(e.get("interval", 0)) for e in undone}))

    @staticmethod
    def uniform(a: int, b: int) -> List[float]:
        return [(f - a) / (b - a) for f in range(a + 1, b)]

    def interval_at(self, time: int) -> int:
        """The interval holding frame `time` (the first or last one outside the keys)."""
        for k, (a, b) in enumerate(zip(self.times, self.times[1:])):
            if time < b:
                return k
        return len(self.sessions) - 1

    def inbetween_times(self, interval: int) -> List[int]:
        return list(range(self.times[interval] + 1, self.times[interval + 1]))

    def all_times(self) -> List[int]:
        return list(range(self.times[0], self.times[-1] + 1))

    def t_of(self, time: int) -> Tuple[int, float]:
        k = self.interval_at(time)
        a, b = self.times[k], self.times[k + 1]
        return k, min(1.0, max(0.0, (time - a) / (b - a)))

    # The tools -----------------------------------------------------------------------------------
    def _record(self, interval: int, result: dict) -> None:
        if result.get("edit"):
            self.edits.append(dict(result["edit"], interval=interval))

    def apply_guide(self, mode: str, points: Points, time: int) -> dict:
        """One guide stroke of a guide mode, in the interval holding `time`: what it did."""
        if mode not in GUIDE_MODES:
            raise ValueError("not a guide mode: %s (%s)" % (mode, ", ".join(GUIDE_MODES)))
        k = self.interval_at(time)
        result = self.sessions[k].apply_guide(mode, [tuple(p) for p in points])
        result["interval"] = k
        self._record(k, result)
        self.guides.append({"mode": mode, "interval": k, "time": time, "points": [list(p) for p in points]})
        return result

    def add_breakdown(self, strokes: Sequence[Tuple[Points, float]], time: int) -> dict:
        """Strokes drawn on a frame between the keys become a breakdown key there (seed 6.4): the
        strokes of the keys it matches go A → breakdown → B."""
        k, t = self.t_of(time)
        if not 0 < t < 1:
            return {"op": "breakdown", "applied": False, "interval": k, "detail": "frame %d is a key: draw a breakdown on a frame between the keys" % time}
        drawing = toonalgo.Graph(self.width, self.height)
        for points, width in strokes:
            if len(points) >= 2:
                drawing.add_stroke([tuple(p) for p in points], width)
        if len(drawing) == 0:
            return {"op": "breakdown", "applied": False, "interval": k, "detail": "no strokes to make a breakdown of"}
        edit = {"op": "breakdown", "t": t, "graph": json.loads(drawing.to_json()), "interval": k}
        result = self.sessions[k].apply_edits([edit], "", k)[0]
        result.update(interval=k, detail="a breakdown of %d stroke(s) at frame %d (t = %.3f)" % (len(drawing), time, t))
        self.edits.append(edit)
        self.guides.append({"mode": "breakdown", "interval": k, "time": time, "points": [[list(p) for p in pts] for pts, _ in strokes]})
        return result

    def set_ease(self, interval: int, ease: str) -> dict:
        """The interval's timing chart: its frames evenly spaced, then eased."""
        if ease not in EASES:
            raise ValueError("ease must be one of %s" % ", ".join(EASES))
        a, b = self.times[interval], self.times[interval + 1]
        edit = {"op": "timing", "t": self.uniform(a, b), "ease": ease, "interval": interval}
        result = self.sessions[interval].apply_edits([edit], "", interval)[0]
        result.update(interval=interval, detail="timing of frames %d–%d: %s" % (a, b, ease))
        self.edits.append(edit)
        return result

    # Frames --------------------------------------------------------------------------------------
    def frame(self, time: int) -> "toonalgo.Graph":
        if time in self.keys:
            return self.keys[time]
        k = self.interval_at(time)
        i = time - self.times[k] - 1
        timing = self.sessions[k].timing
        return self.sessions[k].frame(timing[i] if 0 <= i < len(timing) else self.t_of(time)[1])

    def render(self, time: int) -> bytes:
        return self.frame(time).render(self.width, self.height)

    def render_interval(self, interval: int) -> Dict[int, bytes]:
        """Every inbetween of an interval as BGRA bytes (time → pixels), rendered on two threads."""
        times = self.inbetween_times(interval)
        frames = self.sessions[interval].render_frames(self.sessions[interval].timing[:len(times)], self.width, self.height)
        return dict(zip(times, frames))

    def render_times(self, times: Sequence[int]) -> Dict[int, bytes]:
        """The frames at `times` as BGRA bytes (time → pixels): keys one by one, each interval's
        inbetweens in one call on two threads."""
        out: Dict[int, bytes] = {}
        by_interval: Dict[int, List[int]] = {}
        for t in times:
            if t in self.keys:
                out[t] = self.render(t)
            else:
                by_interval.setdefault(self.interval_at(t), []).append(t)
        for k, ts in by_interval.items():
            timing, a = self.sessions[k].timing, self.times[k]
            ts_t = [timing[t - a - 1] if 0 <= t - a - 1 < len(timing) else self.t_of(t)[1] for t in ts]
            out.update(zip(ts, self.sessions[k].render_frames(ts_t, self.width, self.height)))
        return out

    def onion(self, time: int) -> "toonalgo.Graph":
        """Key A in red, key B in green and the frame at `time` in ink, for the interval holding it."""
        k = self.interval_at(time)
        out = toonalgo.Graph(self.width, self.height)
        coloured(self.sessions[k].key_a, KEY_A_COLOUR, out)
        coloured(self.sessions[k].key_b, KEY_B_COLOUR, out)
        if time not in self.keys:
            coloured(self.frame(time), INK, out)
        return out

    # The edits file ------------------------------------------------------------------------------
    def document(self) -> dict:
        """The edits file: {"edits": [...]} as `toonalgo inbetween --edits` reads it, with the keys the
        edits were made on (toonalgo-graph documents by frame time: ids as the edits name them), the
        guides drawn, and how many guide shapes the host applied."""
        return {"format": FORMAT, "version": 1, "source": self.source, "keys": self.times,
                "key_graphs": {str(t): json.loads(self.keys[t].to_json()) for t in self.times},
                "edits": self.edits, "guides": self.guides, "shapes_applied": self.shapes_applied, "steps": self.steps}

    def save(self, path: str) -> None:
        write_atomically(path, json.dumps(self.document(), indent=1) + "\n")

    def replay(self, saved: dict) -> List[dict]:
        """A saved document's edits applied again, interval by interval (the CLI's order)."""
        if saved.get("format") != FORMAT:
            raise ValueError("not a %s file" % FORMAT)
        if list(saved.get("keys", [])) != self.times:
            raise ValueError("the edits were made for keys at %s, the layer has keys at %s" % (saved.get("keys"), self.times))
        results = []
        edits = saved.get("edits", [])
        for k, session in enumerate(self.sessions):
            results += session.apply_edits(edits, "", k)
        self.edits = list(edits)
        self.guides = list(saved.get("guides", []))
        self.shapes_applied = int(saved.get("shapes_applied", 0))
        self.steps = [dict(step) for step in saved.get("steps", [])]
        return results

    @staticmethod
    def load(path: str) -> dict:
        with open(path) as f:
            return json.load(f)
