// bench_pli — the OpenToonz adapter on real levels (issue 7; figures in manuals/opentoonz.md).
//
//   bench_pli fills LEVEL_DIR
//       every pair of consecutive frames of every level with fill data: BetweenIT inbetweens at
//       t = 1/4, 1/2, 3/4, and how often their fill regions can be carried (from the nearer key, or
//       the other), why not otherwise; separately for keys with as many strokes (animation drawn by
//       editing copies). Time per transfer and per region tracing.
//       As the CLI matches .pli keys: stroke i with stroke i when the keys have as many strokes
//       (matchInOrder), else automatically; --auto-match: automatically always. --no-contacts: without
//       keepContacts first (the near misses left as the inbetweening made them). --step K: keys K
//       frames apart (2: keys 1, 3, 5 … with a frame between them, as when inbetweening a level).
//       Also: how many quadratics the writer's fit (0.25 px) gives the inbetweens' strokes.
//   bench_pli io LEVEL_DIR
//       read and write time of every level (median of five), bytes per second.
// LEVEL_DIR: tests/data/opentoonz/library (the 84 stock levels).
#include "toonalgo/core/atomic_file.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_fills.h"
#include "toonalgo/opentoonz/quadratic_fit.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

using namespace toonalgo;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> levels(const std::string& dir)
{
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.path().extension() == ".pli") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

double seconds(std::chrono::steady_clock::time_point t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }

double median(std::vector<double> v)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The reason's kind, without the stroke and frame numbers.
std::string kind(const std::string& problem)
{
    for (const char* k : {"came apart", "changed order", "no counterpart", "split into pieces", "runs back and forth", "hidden", "lost an end",
                          "open to closed"})
        if (problem.find(k) != std::string::npos) return k;
    return problem;
}

int fills(const std::string& dir, bool withContacts, bool inOrder, size_t step)
{
    int contactsKept = 0;
    long fitSegments = 0, fitQuadratics = 0;
    double fitSeconds = 0;
    struct Tally {
        int inbetweens = 0, nearer = 0, either = 0;
        std::map<std::string, int> why;
    } all, animation;
    std::vector<double> transferTimes, traceTimes, gaps;
    int traced = 0;
    for (const fs::path& p : levels(dir)) {
        const PliLevel l = readPli(readFile(p.string()));
        for (const PliFrame& f : l.frames) {
            if (f.fills.empty()) continue;
            const auto t0 = std::chrono::steady_clock::now();
            traced += static_cast<int>(fillRegions(f).size());
            traceTimes.push_back(seconds(t0));
        }
        for (size_t k = 0; k + step < l.frames.size(); ++k) {
            const PliFrame &A = l.frames[k], &B = l.frames[k + step];
            if (A.fills.empty() && B.fills.empty()) continue;
            InbetweenSession session(A.drawing, B.drawing);
            if (inOrder && A.drawing.strokeCount() == B.drawing.strokeCount()) session.matchInOrder();  // as the CLI does
            const bool complete = A.drawing.strokeCount() == B.drawing.strokeCount();  // the same subset whatever the matching
            for (const double t : {0.25, 0.5, 0.75}) {
                std::vector<StrokeOrigin> origins;
                const StrokeGraph g = session.frame(t, &origins);
                // The writer's fit of the inbetween's strokes.
                for (const Stroke& s : g.strokes()) {
                    std::vector<double> half;
                    for (double w : s.width) half.push_back(0.5 * w);
                    const auto f0 = std::chrono::steady_clock::now();
                    const ThickQuadraticChain c = fitThickQuadratics(s.points, half, s.closed, 0.25);
                    fitSeconds += seconds(f0);
                    fitSegments += s.closed ? s.size() : s.size() - 1;
                    fitQuadratics += c.quadratics();
                }
                bool carried = false, fromNearer = false;
                std::string problems;
                for (const bool fromA : {t < 0.5, t >= 0.5}) {
                    const PliFrame& key = fromA ? A : B;
                    if (key.fills.empty()) continue;
                    const std::vector<StrokeDescent> descent = descentFrom(origins, fromA);
                    const auto t0 = std::chrono::steady_clock::now();
                    StrokeGraph drawing = g;
                    const ContactRepair repair = withContacts ? keepContacts(key, drawing, descent) : ContactRepair{};
                    const FillTransfer tr = transferFills(key, drawing, descent);
                    transferTimes.push_back(seconds(t0));
                    if (tr.problem.empty()) contactsKept += repair.moved;
                    if (tr.problem.empty()) {
                        carried = true;
                        fromNearer = fromA == (t < 0.5);
                        gaps.push_back(tr.largestGap);
                        break;
                    }
                    problems += (problems.empty() ? "" : " / ") + kind(tr.problem);
                }
                for (Tally* tally : {&all, complete ? &animation : nullptr}) {
                    if (!tally) continue;
                    ++tally->inbetweens;
                    tally->nearer += carried && fromNearer;
                    tally->either += carried;
                    if (!carried) ++tally->why[problems];
                }
            }
        }
    }
    for (const auto& [name, tally] : {std::pair<const char*, const Tally&>{"all pairs", all}, {"keys of equal stroke count", animation}}) {
        std::printf("%-22s %4d inbetweens: fills carried %4d (%.1f %%), %d of them from the nearer key\n", name, tally.inbetweens, tally.either,
                    100.0 * tally.either / std::max(1, tally.inbetweens), tally.nearer);
        for (const auto& [why, n] : tally.why) std::printf("    %4d not: %s\n", n, why.c_str());
    }
    std::printf("contacts kept (stroke ends moved onto the stroke they close a region with): %d\n", contactsKept);
    std::printf("largest gap between a crossing and its strokes, median over carried inbetweens: %.3f px (max %.3f)\n", median(gaps),
                gaps.empty() ? 0.0 : *std::max_element(gaps.begin(), gaps.end()));
    std::printf("transferFills: median %.2f ms, max %.2f ms over %zu calls\n", 1e3 * median(transferTimes),
                transferTimes.empty() ? 0.0 : 1e3 * *std::max_element(transferTimes.begin(), transferTimes.end()), transferTimes.size());
    std::printf("fitThickQuadratics at 0.25 px on the inbetweens: %ld quadratics for %ld polyline segments (%.1f %%), %.1f µs per quadratic\n",
                fitQuadratics, fitSegments, 100.0 * fitQuadratics / std::max(1L, fitSegments), 1e6 * fitSeconds / std::max(1L, fitQuadratics));
    std::printf("fillRegions: %d regions in %zu frames, median %.3f ms a frame\n", traced, traceTimes.size(), 1e3 * median(traceTimes));
    return 0;
}

int io(const std::string& dir)
{
    double bytes = 0, read = 0, write = 0;
    for (const fs::path& p : levels(dir)) {
        const std::string data = readFile(p.string());
        std::vector<double> r, w;
        for (int i = 0; i < 5; ++i) {
            auto t0 = std::chrono::steady_clock::now();
            const PliLevel l = readPli(data);
            r.push_back(seconds(t0));
            t0 = std::chrono::steady_clock::now();
            const std::string out = writePli(l);
            w.push_back(seconds(t0));
        }
        bytes += static_cast<double>(data.size());
        read += median(r);
        write += median(w);
    }
    std::printf("%zu levels, %.1f MB: read %.1f ms (%.1f MB/s), write %.1f ms (%.1f MB/s)\n", levels(dir).size(), bytes / 1e6, 1e3 * read,
                bytes / 1e6 / read, 1e3 * write, bytes / 1e6 / write);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    bool noContacts = false, inOrder = true;
    size_t step = 1;
    for (int i = 3; i < argc; ++i) {
        noContacts = noContacts || std::string(argv[i]) == "--no-contacts";
        inOrder = inOrder && std::string(argv[i]) != "--auto-match";
        if (std::string(argv[i]) == "--step" && i + 1 < argc) step = std::max(1, std::atoi(argv[++i]));
    }
    if (argc < 3 || (std::string(argv[1]) != "fills" && std::string(argv[1]) != "io")) {
        std::fprintf(stderr, "usage: bench_pli fills|io LEVEL_DIR [--no-contacts] [--auto-match] [--step K]\n");
        return 2;
    }
    try {
        return std::string(argv[1]) == "fills" ? fills(argv[2], !noContacts, inOrder, step) : io(argv[2]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
