// bench_segment families / sweep: the generated hard families (segment_families.h) scored against the
// nearest-scribble baseline and the literal seed energy, and Fig. 5.15-style single-parameter sweeps that
// fit the calibrated energy on the dev half (even seeds) and report on the test half (odd seeds).
#include "segment_sweep.h"

#include "segment_families.h"
#include "toonalgo/core/color.h"
#include "toonalgo/render/render.h"
#include "toonalgo/segment/smart_scribbles.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>

namespace toonalgo::bench {
std::vector<std::string> solveLabels(const LabelledCase& c, const ScribbleParams& p)
{
    SmartScribbles solver(c.drawing, p);
    for (const auto& [s, l] : c.scribbles) solver.addScribble(s, l, Locality::Global);
    const Labeling lab = solver.solve();
    std::vector<std::string> out;
    for (int l : lab.strokeLabel) out.push_back(lab.labels[l]);
    return out;
}

namespace {

struct Tally {
    double sum = 0, worst = 1;
    int n = 0;
    unsigned worstSeed = 0;  // the drawing to look at: bench_segment picture FAMILY worstSeed OUT.png
    void add(double a, unsigned seed = 0)
    {
        if (a < worst || n == 0) worstSeed = seed;
        sum += a;
        worst = std::min(worst, a);
        ++n;
    }
    double mean() const { return n ? sum / n : 0; }
};

// Cases are generated once per (family, size, seed) and kept: sweeps solve the same drawings many times.
const LabelledCase& cachedCase(Family f, double size, unsigned seed)
{
    static std::map<std::tuple<int, double, unsigned>, LabelledCase> cache;
    auto key = std::make_tuple(static_cast<int>(f), size, seed);
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, makeCase(f, size, seed)).first;
    return it->second;
}

std::vector<unsigned> seedsOf(const std::string& half, int drawings)
{
    std::vector<unsigned> out;
    for (int k = 0; k < drawings; ++k) {
        if (half == "dev") out.push_back(2 * k);
        else if (half == "test") out.push_back(2 * k + 1);
        else { out.push_back(2 * k); out.push_back(2 * k + 1); }
    }
    return out;
}

// Mean accuracy per family on `seeds` at `size`.
std::map<Family, Tally> score(const ScribbleParams& p, double size, const std::vector<unsigned>& seeds)
{
    std::map<Family, Tally> out;
    for (Family f : allFamilies())
        for (unsigned s : seeds) {
            const LabelledCase& c = cachedCase(f, size, s);
            out[f].add(lengthAccuracy(c.drawing, solveLabels(c, p), c.truth));
        }
    return out;
}

double objective(const std::map<Family, Tally>& t)
{
    // The mean of family means, with the worst family counted once more: a default must not sacrifice one.
    double sum = 0, worst = 1;
    for (const auto& [f, x] : t) { sum += x.mean(); worst = std::min(worst, x.mean()); }
    return (sum + worst) / (t.size() + 1);
}

struct Knob {
    std::string name;
    std::vector<double> values;  // tried values (absolute)
};

std::vector<Knob> knobs(const ScribbleParams& base)
{
    auto around = [](double v) {
        std::vector<double> out;
        for (double f : {0.25, 0.5, 0.707, 1.0, 1.414, 2.0, 4.0}) out.push_back(v * f);
        return out;
    };
    return {{"lambda", around(base.lambda)},
            {"sigma_prox_smooth", around(base.sigmaProxSmooth)},
            {"sigma_dir_smooth", around(base.sigmaDirSmooth)},
            {"sigma_time_smooth", around(base.sigmaTimeSmooth)},
            {"sigma_curv_smooth", around(base.sigmaCurvSmooth)},
            {"sigma_prox_global", around(base.sigmaProxGlobal)},
            {"sigma_dir_data", around(base.sigmaDirData)},
            {"sigma_curv_data", around(base.sigmaCurvData)},
            {"sigma_time_data", {0.0, 1000, 2000, 4000, 8000, 16000, 32000}},
            {"time_floor", {0.0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4}}};
}

double get(const ScribbleParams& p, const std::string& name)
{
    std::map<std::string, double> v{{"lambda", p.lambda}, {"sigma_prox_smooth", p.sigmaProxSmooth}, {"sigma_dir_smooth", p.sigmaDirSmooth},
                                    {"sigma_time_smooth", p.sigmaTimeSmooth}, {"sigma_curv_smooth", p.sigmaCurvSmooth},
                                    {"sigma_prox_global", p.sigmaProxGlobal}, {"sigma_dir_data", p.sigmaDirData},
                                    {"sigma_curv_data", p.sigmaCurvData}, {"time_floor", p.timeFloor},
                                    {"sigma_time_data", p.sigmaTimeData}};
    return v.at(name);
}

double cpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

// Fig. 5.15-style curves: one panel per parameter, accuracy (objective) against the tried value.
void plotCurves(const std::string& path, const std::vector<std::pair<Knob, std::vector<double>>>& curves, const ScribbleParams& chosen)
{
    const int pw = 260, ph = 190, cols = 3, rows = static_cast<int>((curves.size() + cols - 1) / cols);
    cv::Mat img(rows * ph, cols * pw, CV_8UC3, cv::Scalar(255, 255, 255));
    for (size_t k = 0; k < curves.size(); ++k) {
        const auto& [knob, acc] = curves[k];
        const int x0 = static_cast<int>(k % cols) * pw + 40, y0 = static_cast<int>(k / cols) * ph + 25, w = pw - 60, h = ph - 65;
        cv::rectangle(img, {x0, y0}, {x0 + w, y0 + h}, cv::Scalar(180, 180, 180));
        const double lo = 0.5, hi = 1.0;
        for (double g : {0.6, 0.7, 0.8, 0.9, 1.0}) {
            const int y = y0 + h - static_cast<int>((g - lo) / (hi - lo) * h);
            cv::line(img, {x0, y}, {x0 + w, y}, cv::Scalar(230, 230, 230));
            cv::putText(img, cv::format("%.1f", g), {x0 - 32, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.35, cv::Scalar(90, 90, 90));
        }
        std::vector<cv::Point> pts;
        const size_t m = acc.size();
        for (size_t i = 0; i < m; ++i) {
            const int x = x0 + static_cast<int>(w * (m > 1 ? double(i) / (m - 1) : 0.5));
            const int y = y0 + h - static_cast<int>((std::clamp(acc[i], lo, hi) - lo) / (hi - lo) * h);
            pts.emplace_back(x, y);
            cv::putText(img, cv::format("%.3g", knob.values[i]), {x - 12, y0 + h + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.3, cv::Scalar(90, 90, 90));
            if (std::abs(knob.values[i] - get(chosen, knob.name)) < 1e-9 * std::max(1.0, std::abs(knob.values[i])))
                cv::circle(img, {x, y}, 4, cv::Scalar(40, 40, 200), cv::FILLED);
        }
        cv::polylines(img, pts, false, cv::Scalar(160, 90, 20), 2, cv::LINE_AA);
        cv::putText(img, knob.name, {x0, y0 - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    }
    cv::imwrite(path, img);
}

std::string familyFilter;  // comma-separated family names; empty: all

bool wanted(Family f)
{
    if (familyFilter.empty()) return true;
    return ("," + familyFilter + ",").find("," + familyName(f) + ",") != std::string::npos;
}

}  // namespace

void onlyFamilies(const std::string& names) { familyFilter = names; }

void printFamilies(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& ours)
{
    std::printf("%-13s %6s %5s | %-15s | %-15s | %-15s\n", "family", "size", "cases", "ours mean/worst", "seed mean/worst", "nearest m/worst");
    std::map<Family, Tally> overall[3];
    for (Family f : allFamilies())
        for (double size : sizes) {
            if (!wanted(f)) continue;
            Tally t[3];
            double cpu = 0;
            int segmentsSeen = 0;
            for (unsigned s : seedsOf(half, drawings)) {
                const LabelledCase& c = cachedCase(f, size, s);
                const double c0 = cpuSeconds();
                const double a = lengthAccuracy(c.drawing, solveLabels(c, ours), c.truth);
                cpu += cpuSeconds() - c0;
                segmentsSeen += c.drawing.strokeCount();
                const double b = lengthAccuracy(c.drawing, solveLabels(c, ScribbleParams::seed()), c.truth);
                const double n = lengthAccuracy(c.drawing, nearestScribbleLabels(c.drawing, c.scribbles), c.truth);
                t[0].add(a, s); t[1].add(b, s); t[2].add(n, s);
                overall[0][f].add(a); overall[1][f].add(b); overall[2][f].add(n);
            }
            std::printf("%-13s %6.0f %5d | %.3f / %.3f   | %.3f / %.3f   | %.3f / %.3f   (%.0f ms CPU a drawing, %d strokes, ours' worst: seed %u)\n",
                        familyName(f).c_str(), size, t[0].n, t[0].mean(), t[0].worst, t[1].mean(), t[1].worst, t[2].mean(), t[2].worst,
                        1000 * cpu / std::max(1, t[0].n), segmentsSeen / std::max(1, t[0].n), t[0].worstSeed);
            std::fflush(stdout);
        }
    std::printf("all sizes:\n");
    for (Family f : allFamilies())
        if (wanted(f))
            std::printf("%-13s %6s %5d | %.3f / %.3f   | %.3f / %.3f   | %.3f / %.3f\n", familyName(f).c_str(), "all", overall[0][f].n,
                        overall[0][f].mean(), overall[0][f].worst, overall[1][f].mean(), overall[1][f].worst, overall[2][f].mean(), overall[2][f].worst);
}

int families(const std::vector<double>& sizes, int drawings, const std::string& half, const ScribbleParams& ours)
{
    std::printf("Generated families, %s half (%d drawings per family and size), accuracy = share of stroke length in the right label\n",
                half.c_str(), drawings * (half == "all" ? 2 : 1));
    printFamilies(sizes, drawings, half, ours);
    return 0;
}

int sweep(int drawings, int rounds, const std::string& plotPath, const ScribbleParams& start)
{
    // Coordinate descent over single-parameter sweeps on the dev half at 1024 px, from `start`.
    ScribbleParams best = start;
    const std::vector<unsigned> dev = seedsOf("dev", drawings);
    double bestScore = objective(score(best, 1024, dev));
    std::printf("start: objective %.4f (mean of family means with the worst family counted twice)\n", bestScore);
    std::vector<std::pair<Knob, std::vector<double>>> curves;
    for (int round = 0; round < rounds; ++round) {
        curves.clear();
        for (const Knob& knob : knobs(best)) {
            std::vector<double> acc;
            double pick = get(best, knob.name);
            for (double v : knob.values) {
                ScribbleParams p = best;
                p.set(knob.name, v);
                const auto t = score(p, 1024, dev);
                const double o = objective(t);
                acc.push_back(o);
                std::printf("round %d %-18s %10.4g: %.4f |", round, knob.name.c_str(), v, o);
                for (const auto& [f, x] : t) std::printf(" %s %.3f", familyName(f).c_str(), x.mean());
                std::printf("\n");
                std::fflush(stdout);
                if (o > bestScore + 1e-4) { bestScore = o; pick = v; }
            }
            best.set(knob.name, pick);
            curves.emplace_back(knob, acc);
            std::printf("  -> %s = %.4g (objective %.4f)\n", knob.name.c_str(), pick, bestScore);
        }
    }
    std::printf("fitted:");
    for (const Knob& k : knobs(best)) std::printf(" %s=%.4g", k.name.c_str(), get(best, k.name));
    std::printf("\n");
    if (!plotPath.empty()) plotCurves(plotPath, curves, best);
    std::printf("Fitted parameters on the test half (odd seeds), all sizes:\n");
    printFamilies({512, 1024, 2048}, drawings, "test", best);
    return 0;
}

int picture(Family f, double size, unsigned seed, const std::string& path, const ScribbleParams& ours)
{
    const LabelledCase c = makeCase(f, size, seed);
    const std::vector<std::vector<std::string>> panels{c.truth, solveLabels(c, ours), solveLabels(c, ScribbleParams::seed()),
                                                       nearestScribbleLabels(c.drawing, c.scribbles)};
    const char* names[] = {"truth", "ours", "--preset seed", "nearest scribble"};
    static const Rgba palette[] = {{0.9, 0.1, 0.29, 1}, {0.24, 0.7, 0.29, 1}, {0.26, 0.39, 0.85, 1}, {0.96, 0.51, 0.19, 1},
                                   {0.57, 0.12, 0.71, 1}, {0.27, 0.8, 0.85, 1}};
    auto colourOf = [&](const std::string& l) {
        if (l.rfind("part", 0) != 0) return Rgba{0.6, 0.6, 0.6, 1};
        return palette[std::stoi(l.substr(4)) % 6];
    };
    RenderOptions view;
    view.scale = 512.0 / size;
    std::vector<Raster> tiles;
    std::vector<std::string> captions;
    for (size_t k = 0; k < panels.size(); ++k) {
        StrokeGraph g = c.drawing;
        for (int i = 0; i < g.strokeCount(); ++i) g.stroke(i).color = formatColor(colourOf(panels[k][i]));
        Raster r = renderGraph(g, view);
        if (k) {
            StrokeGraph sc;
            sc.canvasWidth = sc.canvasHeight = size;
            for (const auto& [st, l] : c.scribbles) {
                Stroke x = st;
                x.color = formatColor(colourOf(l));
                sc.addStrokeWithNodes(std::move(x));
            }
            RenderOptions faint = view;
            faint.opacity = 0.35;
            faint.widthScale = 4;
            drawGraph(r, sc, faint);
        }
        tiles.push_back(std::move(r));
        captions.push_back(k ? cv::format("%s %.3f", names[k], lengthAccuracy(c.drawing, panels[k], c.truth)) : std::string(names[k]));
    }
    writePng(path, contactSheet(tiles, captions, 4));
    // Which term decides: E(φ) of ours and of the truth under ours' energy (smoothness, data), and the
    // segments that differ. E(truth) < E(ours): the minimiser missed; E(truth) > E(ours): the energy is wrong.
    SmartScribbles solver(c.drawing, ours);
    for (const auto& [st, l] : c.scribbles) solver.addScribble(st, l, Locality::Global);
    const Labeling lab = solver.solve();
    std::vector<int> truthSeg(lab.segmentLabel.size(), 0);
    for (size_t i = 0; i < truthSeg.size(); ++i) {
        const std::string& t = c.truth[solver.segments()[i].stroke];
        const auto it = std::find(lab.labels.begin(), lab.labels.end(), t);
        truthSeg[i] = it == lab.labels.end() ? 0 : static_cast<int>(it - lab.labels.begin());
    }
    auto terms = [&](const std::vector<int>& x) {
        double smooth = 0, data = 0;
        for (const CutEdge& e : solver.edges())
            if (x[e.a] != x[e.b]) smooth += e.weight;
        for (size_t i = 0; i < x.size(); ++i) data += solver.params().lambda * (1.0 - lab.affinity[x[i]][i]);
        return std::pair{smooth, data};
    };
    const auto [so, dO] = terms(lab.segmentLabel);
    const auto [st, dt] = terms(truthSeg);
    std::printf("E(ours) = %.3f (smoothness %.3f + data %.3f); E(truth) = %.3f (smoothness %.3f + data %.3f); %s\n", so + dO, so, dO, st + dt, st,
                dt, st + dt < so + dO ? "the minimiser missed a lower energy" : "the energy prefers ours");
    return 0;
}

}  // namespace toonalgo::bench
