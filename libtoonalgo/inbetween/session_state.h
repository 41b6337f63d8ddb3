// libtoonalgo/inbetween/session_state.h (internal) — what an InbetweenSession holds: the two keys as the
// artist has edited them, the matching by stroke ids, redrawn trajectories, the breakdown and the
// models built from them. session.cpp builds and matches; session_guides.cpp applies guide strokes.
#pragma once

#include "toonalgo/inbetween/session.h"

#include <functional>
#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

namespace toonalgo {
namespace inbetween_detail {

// A matched pair by stroke ids, so that it survives edits that renumber the keys' strokes.
struct IdPair {
    int a, b;
    bool reversed;
    int shift = 0;  // closed strokes: B's loop start (StrokeMatch::shift)
};

}  // namespace inbetween_detail

struct InbetweenSession::Impl {
    using IdPair = inbetween_detail::IdPair;
    StrokeGraph A, B;
    MatchParams mp;
    InterpolationParams ip;
    std::vector<IdPair> pairs;
    GlobalMotion motion;  // of the automatic matching (Matching::motion)
    std::map<int, std::function<Vec2(double)>> trajectories;  // by key-A node id
    std::vector<double> timing = uniformTiming(3);
    bool haveBreakdown = false;
    StrokeGraph breakdown;
    double breakdownT = 0.5;
    std::unique_ptr<InbetweenModel> model, before, after;  // main; A → breakdown; breakdown → B
    std::vector<int> coveredA;                             // key-A stroke ids the breakdown takes over
    std::unordered_map<int, int> breakdownToA;             // breakdown stroke id → key-A stroke id

    StrokeGraph& key(Key k) { return k == Key::A ? A : B; }

    // The matching by indices into the current keys (pairs whose strokes are gone are dropped).
    Matching toMatching() const;
    void fromMatching(const Matching& m);
    // The models again from the keys, the pairs, the breakdown and the trajectories (after every edit).
    void rebuild();
};

}  // namespace toonalgo
