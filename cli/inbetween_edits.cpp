#include "inbetween_edits.h"
#include "json_file.h"

#include "toonalgo/core/error.h"

namespace toonalgo::cli {

nlohmann::json readEdits(const std::string& path)
{
    const nlohmann::json j = readJsonDocument(path);
    if (!j.is_object() || !j.contains("edits") || !j["edits"].is_array()) throw Error(path + ": expected {\"edits\": [ … ]}");
    return j["edits"];
}

}  // namespace toonalgo::cli
