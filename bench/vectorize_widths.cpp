// bench_vectorize widths — junction quality against the line width (issue 16): Tabler icons with at
// least two junctions, rendered at 512 px with every line 2–16 px wide, vectorized with reverse drawing,
// the base method and thinning. Per width: CE, SPE (% of the width), the salient-point count error and the
// worst drawing. `--half fit|test` takes the even / odd icons of the selection, so that parameters fitted
// on one half are reported on the other; `--pick-offset K` shifts every pick K icons along the alphabet,
// to draw icons no earlier run has looked at.
#include "toonalgo/io/graph_file.h"
#include "toonalgo/vectorize/vectorize.h"
#include "vectorize_icons.h"
#include "vectorize_metrics.h"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace toonalgo {

int widthsMode(const std::string& dir, int max, const std::string& half, const VectorizeParams& ours, const std::vector<double>& widths,
               const std::string& only, int pickOffset)
{
    using namespace toonalgo::bench;
    constexpr double kCanvas = 512, kScale = kCanvas / 24;
    std::vector<std::filesystem::path> picked;
    for (const auto& f : icons(dir, 100000)) {
        StrokeGraph truth;
        try {
            truth = iconAt(f, kScale, 4);
        } catch (const std::exception&) {
            continue;
        }
        int junctions = 0;
        for (const Node& n : truth.nodes()) junctions += n.valence() >= 3;
        if (junctions >= 2) picked.push_back(f);
    }
    std::vector<std::filesystem::path> spread;  // an even spread over the alphabet, then the half
    const size_t want = std::min<size_t>(picked.size(), 2 * static_cast<size_t>(max));
    for (size_t i = 0; i < want; ++i) {
        const bool even = i % 2 == 0;
        if (half == "all" || (half == "fit" && even) || (half == "test" && !even)) spread.push_back(picked[(i * picked.size() / want + pickOffset) % picked.size()]);
    }
    std::printf("%zu icons with ≥ 2 junctions (%s, offset %d), %g px canvas:", spread.size(), half.c_str(), pickOffset, kCanvas);
    for (const auto& f : spread) std::printf(" %s", f.stem().string().c_str());
    std::printf("\nwidth | CE ours / base / thin | SPE ours / base / thin | |#salient−truth| ours / base / thin | worst SPE ours | base\n");
    VectorizeParams base = ours;
    base.reverseDrawing = false;
    for (double width : widths) {
        Tally o, b, t;
        for (const auto& f : spread) {
            if (!only.empty() && ("," + only + ",").find("," + f.stem().string() + ",") == std::string::npos) continue;  // a comma-separated list
            const StrokeGraph truth = iconAt(f, kScale, width);
            const cv::Mat gray = grayOf(truth);
            const std::string name = f.stem().string();
            const StrokeGraph mine = vectorizeImage(gray, ours).graph, theirs = vectorizeImage(gray, base).graph;
            const Score so = score(mine, truth, width), sb = score(theirs, truth, width);
            o.add(so, name);
            b.add(sb, name);
            if (const char* save = std::getenv("BENCH_SAVE")) {  // the drawing, its truth and both results
                const std::string stem = std::string(save) + "/" + name + "-" + std::to_string(static_cast<int>(width));
                cv::imwrite(stem + ".png", gray);
                saveGraph(stem + ".truth.json", truth);
                saveGraph(stem + ".ours.json", mine);
                saveGraph(stem + ".base.json", theirs);
            }
            if (haveThinning()) t.add(score(thinningBaseline(gray), truth, width), name);
            if (const char* verbose = std::getenv("BENCH_VERBOSE")) {
                std::printf("  %-24s %4.0f px  CE %5.2f  SPE %6.1f  #%d/%d  base CE %5.2f  SPE %6.1f\n", name.c_str(), width, so.ce, so.spe, so.salient, so.salientTruth,
                            sb.ce, sb.spe);
                if (std::string(verbose) == "2") {  // the salient points themselves
                    for (const auto& [label, g] : {std::pair<const char*, const StrokeGraph*>{"truth", &truth}, {"ours", &mine}}) {
                        std::printf("    %-5s", label);
                        for (const Vec2& p : salientPoints(*g)) std::printf(" (%.1f, %.1f)", p.x(), p.y());
                        std::printf("\n");
                    }
                }
            }
        }
        auto m = [](const Tally& x, double v) { return x.n ? v / x.n : 0.0; };
        std::printf("%4.0f px | %5.2f / %5.2f / %5.2f %% | %6.1f / %6.1f / %6.1f %% | %5.2f / %5.2f / %5.2f | %.0f %% %s | %.0f %% %s\n", width, m(o, o.ce), m(b, b.ce),
                    m(t, t.ce), m(o, o.spe), m(b, b.spe), m(t, t.spe), m(o, o.countErr), m(b, b.countErr), m(t, t.countErr), o.worstSpe, o.worstSpeName.c_str(),
                    b.worstSpe, b.worstSpeName.c_str());
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace toonalgo
