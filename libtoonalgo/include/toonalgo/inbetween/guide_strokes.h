// toonalgo/inbetween/guide_strokes.h — guide strokes interpreted by their mode (seed 6.4, issue 20).
//
// In: a session, a guide stroke (a polyline in the keys' coordinates, px, in the order it was drawn)
// and its mode. The guide's geometry decides the key and the operation, as the seed describes:
//   correspondence — along strokes of one key: they lose their matches (unmatch); from a stroke of A to
//                    a stroke of B (either way round): that pair seeds another CTA round (seed);
//   salient        — across a matched pair (start on A's stroke, end on its partner in B): both are split
//                    (split); joining two strokes of one key that meet at a node: they merge (merge);
//   trajectory     — from a moving node of key A toward its partner in B: the node follows it, ends fixed;
//   occlusion      — from the end of a stroke of either key: the stroke is extended past its occlusion.
// Out: what the guide did, or why it did nothing (GuideResult). The session changes only when applied.
#pragma once

#include "toonalgo/inbetween/session.h"

#include <string>

namespace toonalgo {

enum class GuideMode { Correspondence, Salient, Trajectory, Occlusion };

// "correspondence", "salient", "trajectory", "occlusion"; Error listing them for another name.
GuideMode guideModeFromName(const std::string& name);
const char* guideModeName(GuideMode mode);

struct GuideParams {
    double radius = 6.0;       // px: how near a stroke (or node, or stroke end) the guide's ends must lie
    double alongRadius = 4.0;  // px: how near the guide a stroke's samples lie when it runs along them
};

struct GuideResult {
    GuideMode mode = GuideMode::Correspondence;
    std::string op;       // unmatch, seed, split, merge, trajectory, occlusion; empty when nothing fit
    bool applied = false;
    std::string detail;   // one line: what it did, or why not
    Key key = Key::A;     // unmatch, merge, occlusion: the key acted on
    int count = 0;        // unmatch: matches removed; occlusion: pieces of the extension
    int strokeA = -1;     // seed, split: key A's stroke id; merge: the merged stroke's id (in `key`);
                          // occlusion: the extended stroke's id (in `key`)
    int strokeB = -1;     // seed, split: key B's stroke id
    int node = -1;        // trajectory: key A's node id
    Polyline guide;       // the guide as applied (split and seed: oriented from A to B)
};

// Interprets one guide and applies it to the session.
GuideResult applyGuide(InbetweenSession& session, GuideMode mode, const Polyline& guide, const GuideParams& params = {});

}  // namespace toonalgo
