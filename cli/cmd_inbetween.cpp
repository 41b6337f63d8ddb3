// toonalgo inbetween — BetweenIT inbetweens between consecutive keys (seed chapter 6).
#include "args.h"
#include "inbetween_edits.h"
#include "inbetween_kra.h"
#include "kra_output.h"
#include "drawing_input.h"
#include "inbetween_level.h"
#include "inbetween_scene.h"
#include "commands.h"
#include "progress_bar.h"
#include "stats.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/io/graph_file.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/render/render.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <future>
#include <mutex>
#include <thread>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace toonalgo::cli {
namespace {

std::vector<double> parseTiming(const std::string& text)
{
    std::vector<double> t;
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end || !(v > 0 && v < 1)) throw UsageError{"--timing expects values strictly between 0 and 1, got '" + item + "'"};
        t.push_back(v);
    }
    if (t.empty()) throw UsageError{"--timing needs at least one value"};
    return t;
}

nlohmann::ordered_json describe(const StrokeGraph& a, const StrokeGraph& b, const Matching& m)
{
    nlohmann::ordered_json pairs = nlohmann::ordered_json::array(), unmatchedA = nlohmann::ordered_json::array(),
                           unmatchedB = nlohmann::ordered_json::array(), salient = nlohmann::ordered_json::array();
    for (const StrokeMatch& p : m.pairs) {
        pairs.push_back({{"a", a.stroke(p.a).id}, {"b", b.stroke(p.b).id}, {"reversed", p.reversed}, {"E", p.error}});
        const Stroke& sa = a.stroke(p.a);
        const Stroke& sb = b.stroke(p.b);
        salient.push_back({a.node(sa.from).id, b.node(p.reversed ? sb.to : sb.from).id});
    }
    for (int i : m.unmatchedA) unmatchedA.push_back(a.stroke(i).id);
    for (int i : m.unmatchedB) unmatchedB.push_back(b.stroke(i).id);
    const double matched = a.strokeCount() ? static_cast<double>(m.pairs.size()) / a.strokeCount() : 1.0;
    return {{"matched_pairs", pairs}, {"unmatched_a", unmatchedA}, {"unmatched_b", unmatchedB},
            {"matched_share", matched}, {"salient_point_pairs", salient}};
}

}  // namespace

int runInbetween(const Argv& argv)
{
    Args a("inbetween", "KEY_A KEY_B [KEY_C ...] -o OUTDIR [options]",
           "BetweenIT: strokes matched automatically by correspondence tracing (order and direction of drawing do not\n"
           "matter), nodes moved on logarithmic spirals, strokes interpolated intrinsically and warped to keep smooth\n"
           "junctions smooth. Writes OUTDIR/inbetween_0001.<ext> … (the keys' format) and OUTDIR/report.json.\n"
           "OpenToonz: toonalgo inbetween LEVEL.pli --keys 1,5,9 -o OUT.pli fills the frames between the keys;\n"
           "toonalgo inbetween SCENE.tnz --column 1 -o OUT.tnz takes keys and timing from the xsheet.");
    a.positionals("KEY...", 1, -1, "two or more keys (.json, .svg, .scap) in time order, one OpenToonz .pli level with --keys,\n"
                  "or one Krita document (.kra) with --layer (an animated paint layer)");
    a.option("--keys", "K1,K2,...", "with a .pli level: its key frame numbers; with a .kra: keyframe times (default: all)");
    a.option("--layer", "NAME", "with a .kra: the animated paint layer; a new layer '<NAME> inbetweens' gets every frame");
    a.option("--column", "N", "with a .tnz scene: the xsheet column (1-based) to inbetween", "1");
    a.option("--drawings", "DIR", "with a .tnz scene: the project's +drawings folder");
    a.flag("--in-place", "with a .pli level, .tnz scene or .kra document: replace it (atomically, the old file kept as .bak)");
    a.option("-o,--output", "OUTDIR", "folder for the inbetweens (created)");
    a.option("--frames", "N", "inbetweens between each pair of keys, at t = i/(N+1)", "3");
    a.option("--timing", "t1,t2,...", "explicit t values in (0, 1) (a timing chart), instead of --frames");
    a.option("--ease", "MODE", "linear, in, out or inout, applied to the t values", "linear");
    a.option("--edits", "EDITS.json", "the artist's tools as a list of operations (manuals/inbetweening.md)");
    a.option("--guides", "GUIDES.json", "guide strokes (a toonalgo-graph; each stroke's \"mode\": correspondence, salient,\n"
             "trajectory or occlusion), applied in drawing order after the edits; report.json says what each did");
    a.flag("--smooth-keys", "keep trajectories C1-continuous through the inner keys");
    a.option("--match", "order|auto", "with a .pli or .tnz: stroke i with stroke i where similar, then automatic (order; the default when the keys have as many strokes), or automatic only");
    a.option("--onion", "OUT.png", "onion skin of the first two keys and their inbetweens");
    a.option("--trajectories", "OUT.png", "the nodes' paths between the keys, over the keys");
    a.option("--threshold", "T_E", "stroke similarity threshold of the matching", "1");
    a.option("--texture", "splats|lines", "raster keys (.kra paint layers): inbetweens drawn with the keys' own pixels (splats) or as plain lines", "splats");
    declareFitTolerance(a);
    a.option("--stats", "FILE", "write counts and stage timings as JSON");
    if (!a.parse(argv)) return 0;
    if (isPli(a.inputs()[0])) return inbetweenLevel(a);
    if (isKra(a.inputs()[0])) return inbetweenKra(a);
    if (std::filesystem::path(a.inputs()[0]).extension() == ".tnz") return inbetweenScene(a);
    if (a.inputs().size() < 2) throw UsageError{"missing KEY_B: give two or more keys (see 'toonalgo inbetween --help')"};
    const fs::path outDir = a.required("--output");
    std::vector<double> times = a.has("--timing") ? parseTiming(a.get("--timing")) : uniformTiming(a.integer("--frames"));
    if (!a.has("--timing") && (a.integer("--frames") < 1 || a.integer("--frames") > 1000)) throw UsageError{"--frames must be in 1 … 1000"};
    const Ease ease = easeOption(a);
    for (double& t : times) t = applyEase(t, ease);
    MatchParams mp;
    mp.threshold = a.number("--threshold");
    for (const std::string& png : {a.get("--onion"), a.get("--trajectories")})
        if (!png.empty()) refuseOverwrite(png, a.inputs());

    Stats stats("inbetween");
    ProgressBar bar;
    stats.stage("read");
    std::vector<StrokeGraph> keys;
    {
        // Keys are read side by side (parsing is a third of a 505-stroke run); errors come in input order.
        std::vector<std::future<StrokeGraph>> reading;
        for (const std::string& k : a.inputs()) reading.push_back(std::async(std::launch::async, [k] { return loadGraph(k); }));
        for (auto& r : reading) keys.push_back(r.get());
    }
    const std::string ext = fs::path(a.inputs()[0]).extension().string() == ".svg" ? ".svg" : ".json";
    fs::create_directories(outDir);

    nlohmann::ordered_json report;
    report["keys"] = a.inputs();
    report["t"] = times;
    nlohmann::ordered_json intervals = nlohmann::ordered_json::array(), frames = nlohmann::ordered_json::array();
    const nlohmann::json edits = a.has("--edits") ? readEdits(a.get("--edits")) : nlohmann::json::array();
    const fs::path editsBase = a.has("--edits") ? fs::path(a.get("--edits")).parent_path() : fs::path();
    const StrokeGraph guides = a.has("--guides") ? loadGraph(a.get("--guides")) : StrokeGraph();

    // One session per pair of keys: matching, then the artist's edits.
    std::vector<std::unique_ptr<InbetweenSession>> sessions;
    std::vector<nlohmann::ordered_json> editResults, guideResults;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        stats.stage("match");
        sessions.push_back(std::make_unique<InbetweenSession>(keys[k], keys[k + 1], mp));
        sessions.back()->setTiming(times);
        stats.stage("edits");
        editResults.push_back(applyEdits(*sessions.back(), edits, editsBase, static_cast<int>(k)));
        guideResults.push_back(applyGuides(*sessions.back(), guides, static_cast<int>(k)));
    }
    if (a.has("--smooth-keys") && sessions.size() > 1) {
        stats.stage("smooth-keys");
        std::vector<InbetweenSession*> chain;
        for (auto& s : sessions) chain.push_back(s.get());
        blendTrajectoriesAcrossKeys(chain);
    }

    // Every frame of every interval is one job; both cores compute and write them (the sessions are
    // read-only now). Frames are rounded to 1/1000 px: interpolated coordinates carry no exactness.
    struct Job {
        size_t interval, index;
        std::string name;
        std::vector<GuardedStroke> guarded;
        StrokeGraph frame;  // kept for the onion skin (first interval)
    };
    std::vector<Job> jobs;
    for (size_t k = 0; k < sessions.size(); ++k)
        for (size_t i = 0; i < sessions[k]->timing().size(); ++i) {
            char name[64];
            std::snprintf(name, sizeof name, "inbetween_%04d%s", static_cast<int>(jobs.size() + 1), ext.c_str());
            jobs.push_back({k, i, name, {}, {}});
        }
    stats.stage("interpolate");
    const bool keepFrames = a.has("--onion");
    std::atomic<size_t> next{0}, done{0};
    std::exception_ptr failure;
    std::mutex failureLock;
    auto worker = [&] {
        for (size_t j; (j = next++) < jobs.size();) {
            try {
                Job& job = jobs[j];
                StrokeGraph f = sessions[job.interval]->frame(sessions[job.interval]->timing()[job.index], nullptr, &job.guarded);
                const std::string path = (outDir / job.name).string();
                if (ext == ".json") writeFileAtomically(path, writeJsonGraph(f, 3));
                else saveGraph(path, f);
                if (keepFrames && job.interval == 0) job.frame = std::move(f);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failureLock);
                if (!failure) failure = std::current_exception();
                next = jobs.size();
            }
            ++done;
        }
    };
    {
        const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
        std::vector<std::thread> pool;
        for (unsigned w = 1; w < threads; ++w) pool.emplace_back(worker);
        worker();
        for (std::thread& t : pool) t.join();
    }
    if (failure) std::rethrow_exception(failure);
    bar.update(1.0, "inbetweening");
    int frameNo = static_cast<int>(jobs.size());
    std::vector<StrokeGraph> firstSequence;
    for (size_t k = 0; k < sessions.size(); ++k) {
        const InbetweenSession& session = *sessions[k];
        const Matching m = session.matching();
        nlohmann::ordered_json interval = describe(session.key(Key::A), session.key(Key::B), m);
        interval["edits"] = editResults[k];
        if (a.has("--guides")) interval["guides"] = guideResults[k];
        nlohmann::ordered_json fallbacks = nlohmann::ordered_json::array();
        if (k == 0) firstSequence.push_back(session.key(Key::A));
        for (Job& job : jobs) {
            if (job.interval != k) continue;
            frames.push_back({{"file", job.name}, {"from_key", k}, {"t", session.timing()[job.index]}});
            for (const GuardedStroke& g : job.guarded)
                fallbacks.push_back({{"file", job.name}, {"t", g.t}, {"a", g.strokeA}, {"b", g.strokeB}, {"reason", g.reason}, {"fallback", g.fallback}});
            if (k == 0 && keepFrames) firstSequence.push_back(std::move(job.frame));
        }
        // No wild inbetweens: the strokes the guard replaced, and why.
        interval["guard_fallbacks"] = fallbacks;
        stats.count("guard_fallbacks_" + std::to_string(k), static_cast<double>(fallbacks.size()));
        if (k == 0) firstSequence.push_back(session.key(Key::B));
        stats.count("matched_pairs_" + std::to_string(k), static_cast<double>(m.pairs.size()));
        stats.count("unmatched_" + std::to_string(k), static_cast<double>(m.unmatchedA.size() + m.unmatchedB.size()));

        if (k == 0 && a.has("--trajectories")) {
            stats.stage("trajectories");
            const InbetweenModel& model = session.model();
            const StrokeGraph& ka = session.key(Key::A);
            const StrokeGraph& kb = session.key(Key::B);
            RenderOptions opt;
            opt.scale = std::max(1.0, 700.0 / std::max({ka.canvasWidth, ka.canvasHeight, 1.0}));
            Raster r = renderGraph(ka, opt);
            const Rgba faintA{0.85, 0.2, 0.2, 0.35}, faintB{0.1, 0.55, 0.2, 0.35};
            drawGraph(r, kb, opt, &faintB);
            drawGraph(r, ka, opt, &faintA);
            for (int n : model.movingNodes()) {
                std::vector<Vec2> path;
                for (int s = 0; s <= 48; ++s) path.push_back(model.nodeAt(n, s / 48.0) * opt.scale);
                r.drawStroke(path, std::vector<double>(path.size(), 1.0), false, {0.15, 0.3, 0.9, 1});
                for (double t : session.timing()) r.drawDisc(model.nodeAt(n, t) * opt.scale, 2.5, {0.15, 0.3, 0.9, 1});
            }
            writePng(a.get("--trajectories"), r);
        }
        intervals.push_back(interval);
    }
    report["intervals"] = intervals;
    report["frames"] = frames;
    if (a.has("--onion")) {
        stats.stage("onion");
        RenderOptions opt;
        opt.scale = std::max(1.0, 700.0 / std::max({keys[0].canvasWidth, keys[0].canvasHeight, 1.0}));
        writePng(a.get("--onion"), renderOnionSkin(firstSequence, static_cast<int>(firstSequence.size() / 2), opt, 0.6,
                                                   static_cast<int>(firstSequence.size())));
    }
    stats.stage("write");
    writeFileAtomically((outDir / "report.json").string(), report.dump(2) + "\n");
    stats.count("inbetweens", frameNo);
    bar.finish();
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
