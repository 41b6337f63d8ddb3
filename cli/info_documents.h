// cli/info_documents.h — what `toonalgo info` says of the documents that are not one drawing: Krita
// documents (.kra), OpenToonz scenes (.tnz) and palettes (.tpl). Each gives the JSON object of
// `info --json` and the lines of plain `info`.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace toonalgo::cli {

struct DocumentInfo {
    nlohmann::ordered_json json;
    std::string text;
};

bool isDocumentForInfo(const std::string& path);  // .kra, .tnz, .tpl
// Errors (one line) name the file.
DocumentInfo describeDocument(const std::string& path);

}  // namespace toonalgo::cli
