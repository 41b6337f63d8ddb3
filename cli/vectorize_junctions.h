// cli/vectorize_junctions.h — the junction files of `toonalgo vectorize` (manuals/vectorization.md):
// `--junctions` lists every ambiguous region, its entry points and each entry's options (Fig. 4.20),
// `--edits` applies choices from such a listing, so hosts can build the junction UI on the CLI.
#pragma once

#include "toonalgo/vectorize/reverse_drawing.h"
#include "toonalgo/vectorize/vectorize.h"

#include <nlohmann/json.hpp>

#include <string>

namespace toonalgo::cli {

// {"edits": [{"junction": i | "at": [x, y], "entry": k | "entryAt": [x, y], "option": n}, …]}, applied in
// order. Returns one result per edit ({"edit", "junction", "entry", "label", "changed": [...]}).
nlohmann::ordered_json applyJunctionEdits(ReverseDrawing& drawing, const std::string& path);

// `--guides GUIDES`: a drawing (.json, .svg) whose strokes are junction guides in drawing order
// (junction_guides.h), applied to `result` and re-assembled. Returns one result per guide
// ({"guide", "choices": [{"junction", "from", "to", "candidate", "strokeCurvature", "sharp", "changed"}],
// "reason"}); a guide that chose nothing is also reported on stderr.
nlohmann::ordered_json applyJunctionGuides(VectorizeResult& result, const std::string& path);

// The listing (format "toonalgo-junctions", version 1) of the current configuration.
nlohmann::ordered_json listJunctions(const ReverseDrawing& drawing);

}  // namespace toonalgo::cli
