// toonalgo/inbetween/session.h — an inbetweening session with the artist's tools (seed 6.4).
//
// Two keys, their stroke correspondence (kept by stroke id, so topology edits keep earlier matches), the
// timing, redrawn trajectories, occlusions and breakdowns. Every tool is a guide stroke in the keys'
// coordinates, as in the seed. An edit rebuilds only the interpolation model (≈ 1 ms for 500 strokes);
// frames are evaluated on request, so the frame on screen is up to date right after an edit.
#pragma once

#include "toonalgo/inbetween/composite_interpolation.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace toonalgo {

enum class Key { A, B };

class InbetweenSession {
public:
    InbetweenSession(StrokeGraph keyA, StrokeGraph keyB, MatchParams match = {}, InterpolationParams interpolation = {});
    ~InbetweenSession();

    // Correspondence editing.
    void autoMatch();                               // CTA rounds from the best remaining seeds; keeps matches
    bool addSeed(int strokeIdA, int strokeIdB);     // one more CTA round from this pair; false when not similar
    bool addLassoSeed(const Polyline& lasso);       // the most similar unmatched pair with both strokes inside
    // Stroke i of key A with stroke i of key B wherever the two are similar (E < T_E) — the
    // correspondence of keys drawn by editing a copy of the previous one, which OpenToonz's own
    // inbetweener assumes — then the automatic rounds for the rest. It replaces the matching only when
    // it moves the strokes less than the current one does (mean rms distance of corresponding points,
    // within 0.5 px): stroke order that says nothing is ignored. Returns the pairs taken in order (0:
    // kept the current matching).
    int matchInOrder();
    int unmatchAlong(Key key, const Polyline& guide, double radius = 4.0);  // strokes the guide runs along

    // Salient-point editing.
    // The guide runs from a stroke of key A to its partner in key B: each is split at the point closest to
    // the guide's start (A) or end (B), and the four parts are matched in order.
    bool splitAlong(const Polyline& guide, double radius = 6.0);
    // The guide joins two strokes of one key that meet at a node: they become one stroke.
    bool mergeAlong(Key key, const Polyline& guide, double radius = 6.0);

    // Trajectory redrawing: the node of key A nearest the guide's start follows the guide, retro-fitted by
    // a similarity so that it runs exactly from the node's position in key A to the one in key B.
    bool redrawTrajectory(const Polyline& guide, double radius = 6.0);
    // The node redrawTrajectory would take: key A's moving node nearest p within `radius` (index), or −1.
    int trajectoryNodeNear(const Vec2& p, double radius = 6.0) const;
    // Any trajectory for key A's node `nodeId` (f(0), f(1) should be its key positions); kept across edits.
    void setTrajectory(int nodeId, std::function<Vec2(double)> trajectory);

    // Occluded lines: the guide extends the stroke of `key` whose end is nearest its start; the extension
    // is cut where it crosses other strokes and its pieces alternate hidden / visible (the first hidden).
    // Returns the number of pieces of the extension.
    int extendOccluded(Key key, const Polyline& guide, double radius = 6.0);
    // Piece k of a stroke's extension (0 = the first after the original end).
    void setPieceVisible(Key key, int strokeId, int piece, bool visible);

    // Breakdowns: a drawn intermediate key at t for the strokes it contains (all of them or a subset).
    void addBreakdown(StrokeGraph breakdown, double t);

    void setTiming(std::vector<double> t);
    const std::vector<double>& timing() const;

    StrokeGraph frame(double t) const;
    // The same, with where each stroke comes from (InbetweenModel::frame); strokes a breakdown drew
    // have no origin in the keys (−1).
    StrokeGraph frame(double t, std::vector<StrokeOrigin>* origins) const;
    // The same, also listing the strokes the wild-inbetween guard replaced (appended to *guarded).
    StrokeGraph frame(double t, std::vector<StrokeOrigin>* origins, std::vector<GuardedStroke>* guarded) const;
    std::vector<StrokeGraph> frames() const;  // at timing()
    const StrokeGraph& key(Key k) const;
    Matching matching() const;                // indices into the current keys
    const InbetweenModel& model() const;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

// Beyond the seed (its 7.5.1 notes that spiral motions are smooth between two keys but not across a
// sequence): makes every node's trajectory C¹ through the keys of a chain of sessions (session k runs
// from key k to key k+1, and its key B is session k+1's key A). At each inner key the velocity becomes
// the mean of the incoming and the outgoing one; each trajectory gets the cubic Hermite correction
// H0(t)·Δv0 + H1(t)·Δv1 with H0 = t(1−t)², H1 = t²(t−1), which keeps its key positions.
void blendTrajectoriesAcrossKeys(std::vector<InbetweenSession*>& chain);

}  // namespace toonalgo
