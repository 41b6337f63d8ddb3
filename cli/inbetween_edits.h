// cli/inbetween_edits.h — the JSON edits file of `toonalgo inbetween --edits` (manuals/inbetweening.md):
// the artist's tools of seed 6.4 as a list of operations, so hosts can build their UI on it.
#pragma once

#include "toonalgo/inbetween/session.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace toonalgo::cli {

// Applies the edits whose "interval" (default 0) is `interval`, in order. Returns one result object per
// edit applied ({"op", "applied", …}). Throws Error naming the edit for malformed entries.
nlohmann::ordered_json applyEdits(InbetweenSession& session, const nlohmann::json& edits, const std::filesystem::path& base,
                                  int interval);

// Reads and checks the file: {"edits": [ … ]}.
nlohmann::json readEdits(const std::string& path);

}  // namespace toonalgo::cli
