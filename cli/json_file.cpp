#include "json_file.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"

namespace toonalgo::cli {

nlohmann::json readJsonDocument(const std::string& path)
{
    try {
        return nlohmann::json::parse(readFile(path));
    } catch (const nlohmann::json::exception& e) {
        std::string what = e.what();
        const size_t cut = what.find("] ");
        throw Error(path + ": malformed JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
    }
}

nlohmann::json readJsonMember(const std::string& path, const char* key)
{
    const nlohmann::json j = readJsonDocument(path);
    if (!j.is_object() || !j.contains(key)) throw Error(path + ": expected an object with \"" + key + "\"");
    return j[key];
}

}  // namespace toonalgo::cli
