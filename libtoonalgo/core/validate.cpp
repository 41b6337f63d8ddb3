#include "toonalgo/core/validate.h"

#include "toonalgo/core/arc_length.h"
#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace toonalgo {

std::vector<std::string> findProblems(const StrokeGraph& g, double tolerance)
{
    std::vector<std::string> problems;
    auto strokeName = [&](int i) { return "stroke " + std::to_string(g.stroke(i).id); };
    auto nodeName = [&](int i) { return "node " + std::to_string(g.node(i).id); };

    std::unordered_set<int> ids;
    for (int i = 0; i < g.nodeCount(); ++i) {
        const Node& n = g.node(i);
        if (!ids.insert(n.id).second) problems.push_back("duplicate node id " + std::to_string(n.id));
        if (!n.pos.allFinite()) problems.push_back(nodeName(i) + " has a non-finite position");
        for (const StrokeEnd& e : n.ends) {
            if (e.stroke < 0 || e.stroke >= g.strokeCount()) {
                problems.push_back(nodeName(i) + " refers to a stroke that does not exist");
                continue;
            }
            const Stroke& s = g.stroke(e.stroke);
            if ((e.last ? s.to : s.from) != i)
                problems.push_back(nodeName(i) + " lists an end of " + strokeName(e.stroke) + " that is not at it");
        }
    }
    ids.clear();
    for (int i = 0; i < g.strokeCount(); ++i) {
        const Stroke& s = g.stroke(i);
        const std::string name = strokeName(i);
        if (!ids.insert(s.id).second) problems.push_back("duplicate stroke id " + std::to_string(s.id));
        const int minPoints = s.closed ? 3 : 2;
        if (s.size() < minPoints) {
            problems.push_back(name + " has " + std::to_string(s.size()) + " points, needs at least " +
                               std::to_string(minPoints));
        }
        bool finite = true;
        for (const Vec2& p : s.points) finite = finite && p.allFinite();
        if (!finite) problems.push_back(name + " has a non-finite point");
        auto checkArray = [&](const std::vector<double>& v, const char* field, bool optional) {
            if (v.empty() && optional) return;
            if (v.size() != s.points.size()) {
                problems.push_back(name + ": '" + field + "' has " + std::to_string(v.size()) + " values for " +
                                   std::to_string(s.points.size()) + " points");
                return;
            }
            for (double x : v)
                if (!std::isfinite(x)) { problems.push_back(name + ": '" + field + "' has a non-finite value"); return; }
        };
        checkArray(s.width, "width", false);
        checkArray(s.time, "time", true);
        checkArray(s.pressure, "pressure", true);
        for (double w : s.width)
            if (w < 0) { problems.push_back(name + " has a negative width"); break; }
        if (finite && s.size() >= 2 && strokeLength(s.points, s.closed) <= 0)
            problems.push_back(name + " has zero length");
        const bool fromOk = s.from >= 0 && s.from < g.nodeCount();
        const bool toOk = s.to >= 0 && s.to < g.nodeCount();
        if (!fromOk || !toOk) {
            problems.push_back(name + " refers to a node that does not exist");
            continue;
        }
        if (s.closed && s.from != s.to) problems.push_back(name + " is closed but starts and ends at different nodes");
        if (s.points.empty()) continue;
        const Vec2 last = s.closed ? s.points.front() : s.points.back();
        if (finite && (g.node(s.from).pos - s.points.front()).norm() > tolerance)
            problems.push_back(name + " does not start at its node " + std::to_string(g.node(s.from).id));
        if (finite && (g.node(s.to).pos - last).norm() > tolerance)
            problems.push_back(name + " does not end at its node " + std::to_string(g.node(s.to).id));
        const auto& fe = g.node(s.from).ends;
        const auto& te = g.node(s.to).ends;
        if (std::find(fe.begin(), fe.end(), StrokeEnd{i, false}) == fe.end() ||
            std::find(te.begin(), te.end(), StrokeEnd{i, true}) == te.end())
            problems.push_back(name + " is missing from the incident list of its nodes");
    }
    return problems;
}

void validate(const StrokeGraph& g, double tolerance)
{
    const std::vector<std::string> problems = findProblems(g, tolerance);
    if (problems.empty()) return;
    std::string msg = "invalid stroke graph: " + problems.front();
    if (problems.size() > 1) msg += " (and " + std::to_string(problems.size() - 1) + " more problems)";
    throw Error(msg);
}

namespace {

void appendVertex(Stroke& out, const Stroke& s, int k)
{
    out.points.push_back(s.points[k]);
    out.width.push_back(k < static_cast<int>(s.width.size()) ? s.width[k] : 1.0);
    if (s.hasTime()) out.time.push_back(s.time[k]);
    if (s.hasPressure()) out.pressure.push_back(s.pressure[k]);
}

void dropLastVertex(Stroke& out)
{
    out.points.pop_back();
    out.width.pop_back();
    if (out.hasTime()) out.time.pop_back();
    if (out.hasPressure()) out.pressure.pop_back();
}

}  // namespace

CleanupReport cleanup(StrokeGraph& g, double minSegment)
{
    CleanupReport report;
    std::vector<int> degenerate;
    for (int i = 0; i < g.strokeCount(); ++i) {
        Stroke& s = g.stroke(i);
        Stroke out = s;
        out.points.clear();
        out.width.clear();
        out.time.clear();
        out.pressure.clear();
        for (int k = 0; k < s.size(); ++k) {
            const bool nearPrevious = !out.points.empty() && (s.points[k] - out.points.back()).norm() < minSegment;
            if (nearPrevious) {
                ++report.removedVertices;
                // The last vertex of an open stroke sits on its node: it replaces its near neighbour
                // (but never the first vertex, which sits on the other node).
                const bool lastOpen = !s.closed && k == s.size() - 1;
                if (!lastOpen || out.size() == 1) continue;
                dropLastVertex(out);
            }
            appendVertex(out, s, k);
        }
        while (s.closed && out.size() > 1 && (out.points.back() - out.points.front()).norm() < minSegment) {
            dropLastVertex(out);
            ++report.removedVertices;
        }
        const bool tooShort = out.size() < (s.closed ? 3 : 2) || strokeLength(out.points, s.closed) < minSegment;
        s = std::move(out);
        if (tooShort) degenerate.push_back(i);
    }
    report.removedStrokes = static_cast<int>(degenerate.size());
    g.removeStrokes(degenerate);
    const int before = g.nodeCount();
    g.removeIsolatedNodes();
    report.removedNodes = before - g.nodeCount();
    g.sortAllEnds();
    return report;
}

}  // namespace toonalgo
