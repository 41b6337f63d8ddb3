// toonalgo/io/inbetween_edits.h — the artist's edits of an inbetweening session as JSON: the one edits
// format every host uses (the CLI's --edits and --guides, the Python module, the Krita plugin's
// DOC.kra.toonalgo-edits.json). Format: manuals/inbetweening.md, "The artist's tools".
#pragma once

#include "toonalgo/inbetween/guide_strokes.h"

#include <nlohmann/json.hpp>

#include <filesystem>

namespace toonalgo {

// Applies the edits whose "interval" (default 0) is `interval`, in order. Returns one result object per
// edit applied ({"edit", "op", "applied", …}). Throws Error "edits[i]: …" (one line) for malformed
// entries. `base`: the folder a breakdown's "file" is relative to.
nlohmann::ordered_json applyEdits(InbetweenSession& session, const nlohmann::json& edits, const std::filesystem::path& base, int interval);

// A guide's result as JSON: {"mode", "op", "applied", "detail", …, "edit"}, where "edit" is the edits
// entry that does the same thing to the same session (absent when nothing was applied).
nlohmann::ordered_json guideResultJson(const GuideResult& result);

// The guides of a toonalgo-graph: its strokes in drawing order, each with the string property "mode"
// (correspondence, salient, trajectory, occlusion) and optionally "interval" (default "0") and "radius"
// (px). Applies those of `interval`; one guideResultJson per guide, with "guide": its stroke index.
nlohmann::ordered_json applyGuides(InbetweenSession& session, const StrokeGraph& guides, int interval);

}  // namespace toonalgo
