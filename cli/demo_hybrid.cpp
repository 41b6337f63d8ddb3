// The hybrid-drawing part of `toonalgo demo`: the chapter's finger edit (seed 3.4.1, Fig. 3.8) through the
// `hybrid` command itself — a procedural charcoal hand, one finger bent, its grain carried along.
#include "commands.h"
#include "demo_sections.h"

#include "toonalgo/core/image_file.h"
#include "toonalgo/hybrid/textured_drawings.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/render/render.h"


#include <cmath>

namespace toonalgo::cli {

namespace {

// A close-up: `scale`× the drawing px around `centre`, cut from a picture rendered at that scale.
bool writeCloseUp(const std::filesystem::path& from, const Vec2& centre, int scale, int halfSize, const std::filesystem::path& to)
{
    const cv::Mat big = readImageFile(from.string(), 1 /* cv::IMREAD_COLOR */);
    const cv::Rect box = cv::Rect(static_cast<int>(std::lround(centre.x() * scale)) - halfSize * scale,
                                  static_cast<int>(std::lround(centre.y() * scale)) - halfSize * scale, 2 * halfSize * scale, 2 * halfSize * scale) &
                         cv::Rect(0, 0, big.cols, big.rows);
    if (box.empty()) return false;
    writePng(to.string(), big(box));
    return true;
}

}  // namespace

void demoHybrid(const std::filesystem::path& /*samples*/, const std::filesystem::path& out, DemoReport& report)
{
    const StrokeGraph hand = handScene();
    const auto file = [&](const char* name) { return (out / name).string(); };
    saveGraph(file("hand.json"), hand);
    // The index finger (stroke 3) turned 0.6 rad about its base: the line edit.
    StrokeGraph edited = hand;
    const Vec2 base(162, 130);
    const Eigen::Affine2d bend = Eigen::Translation2d(base) * Eigen::Rotation2Dd(0.6) * Eigen::Translation2d(-base);
    for (Vec2& p : edited.stroke(3).points) p = bend * p;
    edited.node(edited.stroke(3).from).pos = edited.stroke(3).points.front();
    saveGraph(file("hand.edited.json"), edited);
    if (runHybrid({"texture", file("hand.json"), "--medium", "charcoal", "--seed", "8", "-o", file("hand.png")}) != 0 ||
        runHybrid({"build", file("hand.png"), "--graph", file("hand.json"), "-o", file("hand.hybrid")}) != 0 ||
        runHybrid({"render", file("hand.hybrid"), "--deform", file("hand.edited.json"), "-o", file("hand.edited.png")}) != 0 ||
        runHybrid({"render", file("hand.hybrid"), "--scale", "3", "-o", file("hand.x3.png")}) != 0 ||
        runHybrid({"render", file("hand.hybrid"), "--deform", file("hand.edited.json"), "--scale", "3", "-o", file("hand.edited.x3.png")}) != 0)
        return;
    // The same edit as a plain vector drawing: what a vector layer alone would show.
    RenderOptions o;
    o.ink = {0.1, 0.1, 0.1, 1};
    writePng(file("hand.edited.lines.png"), renderGraph(edited, o));
    const Vec2 tipBefore = base + 100 * Vec2(std::sin(0.22), -std::cos(0.22)) + Vec2(0, 8);
    writeCloseUp(out / "hand.x3.png", tipBefore, 3, 25, out / "hand.tip.png");
    writeCloseUp(out / "hand.edited.x3.png", bend * tipBefore, 3, 25, out / "hand.edited.tip.png");
    report.section("Hybrid drawing: the finger edit",
                   "A charcoal drawing (procedural, seed 8) and its stroke graph become splats mapped to the centerlines "
                   "(toonalgo hybrid build). The index finger's line is then turned 0.6 rad about its base, and the splats "
                   "follow their stroke's frame, each shaped by the edit's Jacobian (hybrid render --deform): the grain "
                   "bends with the line instead of being redrawn flat.");
    report.figure("hand.png", "the drawing", {"hand.json", "hand.hybrid"});
    report.figure("hand.edited.png", "the index finger edited, through the splats", {"hand.edited.json"});
    report.figure("hand.edited.lines.png", "the same edit as plain vector lines");
    report.figure("hand.tip.png", "the fingertip before, 3×");
    report.figure("hand.edited.tip.png", "the fingertip after, 3×: the same grain, turned");
}

}  // namespace toonalgo::cli
