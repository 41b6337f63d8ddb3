#include "json_file.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

namespace toonalgo::cli {

nlohmann::json readJsonDocument(const std::string& path)
{
    const std::string text = readFile(path);
    checkLimit("json_depth", jsonNestingDepth(text, limits().jsonDepth), path, "JSON nesting depth");
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw Error(path + ": malformed JSON: " + jsonErrorText(e));
    }
}

std::string jsonErrorText(const nlohmann::json::exception& e)
{
    const std::string what = e.what();
    const size_t cut = what.find("] ");
    return cut == std::string::npos ? what : what.substr(cut + 2);
}

nlohmann::json readJsonMember(const std::string& path, const char* key)
{
    const nlohmann::json j = readJsonDocument(path);
    if (!j.is_object() || !j.contains(key)) throw Error(path + ": expected an object with \"" + key + "\"");
    return j[key];
}

}  // namespace toonalgo::cli
