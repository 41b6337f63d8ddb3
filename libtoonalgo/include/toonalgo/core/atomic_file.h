// toonalgo/core/atomic_file.h — writes that never leave a partial or damaged file behind.
#pragma once

#include <string>
#include <string_view>

namespace toonalgo {

// Writes `bytes` to a temporary file next to `path`, flushes it to disk and renames it over `path`.
// On any failure the temporary file is removed, `path` is untouched, and Error is thrown.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Replaces `path` in place, atomically, after copying its current content to `path` + ".bak" (an
// existing backup is replaced). For the --in-place options.
void replaceFileKeepingBackup(const std::string& path, std::string_view bytes);

// Reads a whole file; throws Error naming the path when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace toonalgo
