// cli/json_file.h — reading the small JSON side files of the commands (edits, pins, levels, timing).
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace toonalgo::cli {

// The parsed document; Error "PATH: malformed JSON: …" (one line) when it is not JSON.
nlohmann::json readJsonDocument(const std::string& path);
// nlohmann's message without its "[json.exception.type_error.302] " prefix.
std::string jsonErrorText(const nlohmann::json::exception& e);
// The member `key` of a JSON object file; Error naming the file otherwise.
nlohmann::json readJsonMember(const std::string& path, const char* key);

}  // namespace toonalgo::cli
