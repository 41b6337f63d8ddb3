// Small helpers shared by the tests: building graphs by hand, comparing them, running processes.
#pragma once

#include "toonalgo/core/stroke_graph.h"

#include <algorithm>
#include <opencv2/core.hpp>

#include <QProcess>
#include <QString>
#include <QStringList>

#include <string>
#include <vector>

namespace toonalgo::test {

// Mean x of a BGRA picture's ink (alpha > 128) and how many pixels it has: where a moving drawing is.
struct InkCentroid {
    double x = 0;
    int pixels = 0;
};
inline InkCentroid inkCentroid(const cv::Mat& bgra)
{
    InkCentroid c;
    double sx = 0;
    for (int y = 0; y < bgra.rows; ++y)
        for (int x = 0; x < bgra.cols; ++x)
            if (bgra.at<cv::Vec4b>(y, x)[3] > 128) {
                sx += x + 0.5;
                ++c.pixels;
            }
    c.x = c.pixels ? sx / c.pixels : 0;
    return c;
}

// Distance from p to an open polyline (px).
inline double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& poly)
{
    double best = poly.empty() ? 0 : (p - poly.front()).norm();
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
        const Vec2 d = poly[i + 1] - poly[i];
        const double t = d.squaredNorm() > 0 ? std::clamp((p - poly[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (poly[i] + t * d)).norm());
    }
    return best;
}

inline Stroke makeStroke(std::vector<Vec2> pts, double width = 2.0)
{
    Stroke s;
    s.points = std::move(pts);
    s.width.assign(s.points.size(), width);
    return s;
}

// The Smart Scribbles scene of the Krita tests (200 × 160 px): two groups of four pencil strokes, left
// and right, and one scribble across each, red on the left and blue on the right.
struct LabelledSketch {
    StrokeGraph sketch, scribbles;
};
inline LabelledSketch labelledSketch()
{
    LabelledSketch l;
    l.sketch.canvasWidth = l.scribbles.canvasWidth = 200;
    l.sketch.canvasHeight = l.scribbles.canvasHeight = 160;
    for (int k = 0; k < 4; ++k) {
        l.sketch.addStrokeWithNodes(makeStroke({Vec2(20 + 4 * k, 20), Vec2(22 + 4 * k, 140)}, 2));
        l.sketch.addStrokeWithNodes(makeStroke({Vec2(160 + 4 * k, 20), Vec2(158 + 4 * k, 140)}, 2));
    }
    Stroke red = makeStroke({Vec2(27, 30), Vec2(29, 130)}, 3), blue = makeStroke({Vec2(166, 30), Vec2(164, 130)}, 3);
    red.color = "#ff0000";
    blue.color = "#0000ff";
    l.scribbles.addStrokeWithNodes(red);
    l.scribbles.addStrokeWithNodes(blue);
    return l;
}

// A transparent BGRA frame with a black dash of length × thickness px, its top-left corner at (x, y).
inline cv::Mat dashFrame(int width, int height, int x, int y, int length, int thickness)
{
    cv::Mat m(height, width, CV_8UC4, cv::Scalar(0, 0, 0, 0));
    m(cv::Rect(x, y, length, thickness) & cv::Rect(0, 0, width, height)).setTo(cv::Scalar(0, 0, 0, 255));
    return m;
}

// Exact equality of everything the JSON contract stores (ids, nodes, per-vertex data, strings).
inline std::string graphDifference(const StrokeGraph& a, const StrokeGraph& b)
{
    if (a.canvasWidth != b.canvasWidth || a.canvasHeight != b.canvasHeight) return "canvas differs";
    if (a.nodeCount() != b.nodeCount()) return "node count " + std::to_string(a.nodeCount()) + " vs " + std::to_string(b.nodeCount());
    if (a.strokeCount() != b.strokeCount()) return "stroke count " + std::to_string(a.strokeCount()) + " vs " + std::to_string(b.strokeCount());
    for (int i = 0; i < a.nodeCount(); ++i) {
        if (a.node(i).id != b.node(i).id) return "node " + std::to_string(i) + " id";
        if (a.node(i).pos != b.node(i).pos) return "node " + std::to_string(a.node(i).id) + " position";
        if (a.node(i).salient != b.node(i).salient) return "node salient flag";
        if (a.node(i).ends != b.node(i).ends) return "node " + std::to_string(a.node(i).id) + " incident order";
    }
    for (int i = 0; i < a.strokeCount(); ++i) {
        const Stroke &s = a.stroke(i), &t = b.stroke(i);
        const std::string n = "stroke " + std::to_string(s.id) + ": ";
        if (s.id != t.id) return n + "id";
        if (s.from != t.from || s.to != t.to) return n + "from/to";
        if (s.closed != t.closed) return n + "closed";
        if (s.points != t.points) return n + "points";
        if (s.width != t.width) return n + "width";
        if (s.time != t.time) return n + "time";
        if (s.pressure != t.pressure) return n + "pressure";
        if (s.label != t.label) return n + "label '" + s.label + "' vs '" + t.label + "'";
        if (s.layer != t.layer) return n + "layer '" + s.layer + "' vs '" + t.layer + "'";
        if (s.color != t.color) return n + "color '" + s.color + "' vs '" + t.color + "'";
        if (s.properties != t.properties) return n + "properties";
    }
    return "";
}

struct ProcessResult {
    int exitCode = -1;
    QString out, err;
};

inline ProcessResult run(const QString& program, const QStringList& args)
{
    QProcess p;
    p.start(program, args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace toonalgo::test
