#include "toonalgo/io/graph_file.h"

#include "toonalgo/core/atomic_file.h"
#include "toonalgo/core/error.h"
#include "toonalgo/io/json_graph.h"
#include "toonalgo/io/scap.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace toonalgo {

GraphFormat formatFromPath(const std::string& path)
{
    const size_t dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == "json") return GraphFormat::Json;
    if (ext == "svg") return GraphFormat::Svg;
    if (ext == "scap") return GraphFormat::Scap;
    throw Error(path + ": unknown file type '." + ext + "' (expected .json, .svg or .scap)");
}

StrokeGraph loadGraph(const std::string& path, const SvgReadOptions& svg)
{
    const GraphFormat format = formatFromPath(path);
    const std::string bytes = readFile(path);
    if (bytes.find_first_not_of(" \t\r\n") == std::string::npos) throw Error(path + ": the file is empty");
    try {
        switch (format) {
        case GraphFormat::Json: return readJsonGraph(bytes);
        case GraphFormat::Svg: {
            SvgReadReport report;
            StrokeGraph g = readSvg(bytes, svg, &report);
            // Never a silent empty result: say what the document had that gave no strokes.
            if (const std::string w = report.emptyWarning(); !w.empty()) std::fprintf(stderr, "warning: %s: %s\n", path.c_str(), w.c_str());
            return g;
        }
        case GraphFormat::Scap: return readScap(bytes);
        }
    } catch (const Error& e) {
        throw Error(path + ": " + e.what());
    }
    throw Error(path + ": unsupported format");
}

void saveGraph(const std::string& path, const StrokeGraph& graph, const SvgWriteOptions& svg)
{
    switch (formatFromPath(path)) {
    case GraphFormat::Json: writeFileAtomically(path, writeJsonGraph(graph)); return;
    case GraphFormat::Svg: writeFileAtomically(path, writeSvg(graph, svg)); return;
    case GraphFormat::Scap: writeFileAtomically(path, writeScap(graph)); return;
    }
}

}  // namespace toonalgo
