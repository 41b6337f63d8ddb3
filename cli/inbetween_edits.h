// cli/inbetween_edits.h — the JSON edits file of `toonalgo inbetween --edits` (manuals/inbetweening.md);
// the edits themselves are applied by toonalgo/io/inbetween_edits.h, shared with the Python module.
#pragma once

#include "toonalgo/io/inbetween_edits.h"

#include <string>

namespace toonalgo::cli {

// Reads and checks the file: {"edits": [ … ]}.
nlohmann::json readEdits(const std::string& path);

}  // namespace toonalgo::cli
