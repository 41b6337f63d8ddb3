// toonalgo/core/atomic_file.h — writes that never leave a partial or damaged file behind.
#pragma once

#include <string>
#include <string_view>

namespace toonalgo {

// Writes `bytes` to an unnamed temporary file next to `path` (O_TMPFILE where the filesystem has it),
// flushes it to disk and renames it over `path`, keeping an existing file's permissions. A process
// killed meanwhile leaves `path` as it was and no partial file; on any failure `path` is untouched and
// Error is thrown.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Replaces `path` in place, atomically, after copying its current content to `path` + ".bak" (an
// existing backup is replaced). For the --in-place options.
void replaceFileKeepingBackup(const std::string& path, std::string_view bytes);

// Reads a whole file; throws Error naming the path when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace toonalgo
