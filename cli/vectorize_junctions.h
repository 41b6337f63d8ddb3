// cli/vectorize_junctions.h — the junction files of `toonalgo vectorize` (manuals/vectorization.md):
// `--junctions` lists every ambiguous region, its entry points and each entry's options (Fig. 4.20),
// `--edits` applies choices from such a listing, so hosts can build the junction UI on the CLI.
#pragma once

#include "toonalgo/vectorize/reverse_drawing.h"

#include <nlohmann/json.hpp>

#include <string>

namespace toonalgo::cli {

// {"edits": [{"junction": i | "at": [x, y], "entry": k | "entryAt": [x, y], "option": n}, …]}, applied in
// order. Returns one result per edit ({"edit", "junction", "entry", "label", "changed": [...]}).
nlohmann::ordered_json applyJunctionEdits(ReverseDrawing& drawing, const std::string& path);

// The listing (format "toonalgo-junctions", version 1) of the current configuration.
nlohmann::ordered_json listJunctions(const ReverseDrawing& drawing);

}  // namespace toonalgo::cli
