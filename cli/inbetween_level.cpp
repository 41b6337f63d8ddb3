#include "inbetween_level.h"
#include "drawing_input.h"

#include "commands.h"
#include "inbetween_edits.h"
#include "stats.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/inbetween/session.h"
#include "toonalgo/opentoonz/pli.h"
#include "toonalgo/opentoonz/pli_fills.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

namespace toonalgo::cli {

Ease easeOption(const Args& a)
{
    const std::string e = a.choice("--ease", {"linear", "in", "out", "inout"});
    return e == "in" ? Ease::In : e == "out" ? Ease::Out : e == "inout" ? Ease::InOut : Ease::Linear;
}

bool matchLevelKeys(const Args& a, InbetweenSession& session)
{
    const std::string mode = a.has("--match") ? a.choice("--match", {"order", "auto"}) : "";
    const bool sameCount = session.key(Key::A).strokeCount() == session.key(Key::B).strokeCount();
    return (mode == "order" || (mode.empty() && sameCount)) && session.matchInOrder() > 0;
}

namespace {

void keepKeyStyles(const StrokeGraph& keyA, const StrokeGraph& keyB, const std::vector<StrokeOrigin>& origins, StrokeGraph& inbetween)
{
    for (int i = 0; i < inbetween.strokeCount() && i < static_cast<int>(origins.size()); ++i) {
        Stroke& s = inbetween.stroke(i);
        s.properties.erase("pli_style");
        const int a = origins[i].strokeA >= 0 ? keyA.findStroke(origins[i].strokeA) : -1;
        const int b = origins[i].strokeB >= 0 ? keyB.findStroke(origins[i].strokeB) : -1;
        const Stroke* from = a >= 0 ? &keyA.stroke(a) : b >= 0 ? &keyB.stroke(b) : nullptr;
        if (!from) continue;
        if (auto st = from->properties.find("pli_style"); st != from->properties.end()) s.properties["pli_style"] = st->second;
    }
}

}  // namespace

void LevelInbetweens::make(const InbetweenSession& session, const PliFrame& keyA, const PliFrame& keyB, double t, PliFrame& inbetween)
{
    std::vector<StrokeOrigin> origins;
    inbetween.drawing = session.frame(t, &origins);
    keepKeyStyles(keyA.drawing, keyB.drawing, origins, inbetween.drawing);
    std::string problems;
    for (const bool fromA : {t < 0.5, t >= 0.5}) {
        const PliFrame& key = fromA ? keyA : keyB;
        if (key.fills.empty()) continue;
        const std::vector<StrokeDescent> descent = descentFrom(origins, fromA);
        // The key's contacts first (stroke ends that close its regions), then its fill data.
        StrokeGraph drawing = inbetween.drawing;
        const ContactRepair repair = keepContacts(key, drawing, descent);
        FillTransfer transfer = transferFills(key, drawing, descent);
        if (transfer.problem.empty()) {
            inbetween.drawing = std::move(drawing);
            inbetween.fills = std::move(transfer.fills);
            ++carried;
            contactsKept += repair.moved;
            return;
        }
        problems += (problems.empty() ? "" : "; ") + transfer.problem;
    }
    if (problems.empty()) return;  // neither key has fills
    ++notCarried;
    std::cerr << "note: frame " << inbetween.number << inbetween.suffix << " gets no fill regions: " << problems << "\n";
}

int inbetweenLevel(const Args& a)
{
    const std::string in = a.inputs()[0];
    if (a.inputs().size() != 1) throw UsageError{"give one .pli level (its key frames come from --keys)"};
    const bool inPlace = a.has("--in-place");
    if (!a.has("--output") && !inPlace) throw UsageError{"missing -o OUT.pli (or --in-place)"};
    const std::string out = inPlace ? in : a.get("--output");
    if (std::filesystem::path(out).extension() != ".pli") throw UsageError{"-o must name a .pli level for a .pli input"};
    if (!inPlace) refuseOverwrite(out, a.inputs());
    if (!a.has("--keys")) throw UsageError{"a level needs --keys K1,K2,… (its key frame numbers)"};
    const std::vector<int> keys = a.integers("--keys", 1);
    std::string item;
    if (keys.size() < 2 || !std::is_sorted(keys.begin(), keys.end()) || std::adjacent_find(keys.begin(), keys.end()) != keys.end())
        throw UsageError{"--keys needs two or more increasing frame numbers"};

    Stats stats("inbetween");
    stats.stage("read");
    PliLevel level = loadLevel(in);
    std::map<int, size_t> byNumber;
    for (size_t i = 0; i < level.frames.size(); ++i) byNumber[level.frames[i].number] = i;
    for (int k : keys)
        if (!byNumber.count(k)) throw Error(in + ": no frame " + std::to_string(k));
    const nlohmann::json edits = a.has("--edits") ? readEdits(a.get("--edits")) : nlohmann::json::array();
    const std::filesystem::path editsBase = a.has("--edits") ? std::filesystem::path(a.get("--edits")).parent_path() : std::filesystem::path();

    std::vector<std::unique_ptr<InbetweenSession>> sessions;
    int inOrder = 0;  // key pairs matched stroke for stroke
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        stats.stage("match");
        sessions.push_back(std::make_unique<InbetweenSession>(level.frames[byNumber[keys[k]]].drawing, level.frames[byNumber[keys[k + 1]]].drawing));
        inOrder += matchLevelKeys(a, *sessions.back());
        applyEdits(*sessions.back(), edits, editsBase, static_cast<int>(k));
    }
    if (a.has("--smooth-keys") && sessions.size() > 1) {
        std::vector<InbetweenSession*> chain;
        for (auto& s : sessions) chain.push_back(s.get());
        blendTrajectoriesAcrossKeys(chain);
    }
    // Each gap between keys is filled frame by frame (t = i / gap), or with --frames N / --timing.
    stats.stage("interpolate");
    int added = 0;
    LevelInbetweens made;
    for (size_t k = 0; k < sessions.size(); ++k) {
        const int gap = keys[k + 1] - keys[k];
        std::vector<double> times;
        if (a.has("--timing")) {
            std::stringstream ts(a.get("--timing"));
            while (std::getline(ts, item, ',')) times.push_back(std::strtod(item.c_str(), nullptr));
        } else if (a.has("--frames")) {
            times = uniformTiming(a.integer("--frames"));
        } else {
            for (int i = 1; i < gap; ++i) times.push_back(static_cast<double>(i) / gap);
        }
        // No free frame numbers between the keys: the inbetweens take letters (1a, 1b, …), as OpenToonz
        // names frames inserted between two others.
        const bool letters = static_cast<int>(times.size()) > gap - 1;
        if (letters && times.size() > 26)
            throw Error("no room for " + std::to_string(times.size()) + " inbetweens between frames " + std::to_string(keys[k]) + " and " +
                        std::to_string(keys[k + 1]) + " (at most 26 lettered frames)");
        const Ease ease = easeOption(a);
        for (size_t i = 0; i < times.size(); ++i) {
            PliFrame f;
            f.number = letters ? keys[k] : keys[k] + static_cast<int>(i) + 1;
            if (letters) f.suffix = std::string(1, static_cast<char>('a' + i));
            const double t = applyEase(times[i], ease);
            made.make(*sessions[k], level.frames[byNumber[keys[k]]], level.frames[byNumber[keys[k + 1]]], t, f);
            auto existing = letters ? byNumber.end() : byNumber.find(f.number);
            if (existing != byNumber.end()) level.frames[existing->second] = std::move(f);  // an inbetween slot: replaced
            else {
                if (!letters) byNumber[f.number] = level.frames.size();  // lettered frames never name a key
                level.frames.push_back(std::move(f));
            }
            ++added;
        }
    }
    std::sort(level.frames.begin(), level.frames.end(),
              [](const PliFrame& x, const PliFrame& y) { return x.number != y.number ? x.number < y.number : x.suffix < y.suffix; });
    stats.stage("write");
    const PliReadOptions writing = levelWriteOptions(a);
    if (inPlace) replaceFileKeepingBackup(out, writePli(level, writing));  // the previous level stays as OUT.pli.bak
    else writeFileAtomically(out, writePli(level, writing));
    stats.count("inbetweens", added);
    stats.count("frames", static_cast<double>(level.frames.size()));
    stats.count("inbetweens_filled", made.carried);
    stats.count("inbetweens_unfilled", made.notCarried);
    stats.count("contacts_kept", made.contactsKept);
    stats.count("key_pairs_matched_in_order", inOrder);
    stats.write(a.get("--stats"));
    return 0;
}

}  // namespace toonalgo::cli
