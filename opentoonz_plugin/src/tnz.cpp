// .tnz scenes: levels, level columns, cell runs; rewriting a column (see tnz.h).
#include "toonalgo/opentoonz/tnz.h"

#include "toonalgo/core/error.h"
#include "toonalgo/core/limits.h"

#include <pugixml.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace toonalgo {
namespace {

std::string trim(const std::string& s)
{
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

std::string unquote(std::string s)
{
    s = trim(s);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

// "<cell>ROW COUNT <level id='1'/>FID INC</cell>"
TnzCellRun parseCell(const pugi::xml_node& cell)
{
    std::string before, after;
    int level = -1;
    bool seen = false;
    for (pugi::xml_node c = cell.first_child(); c; c = c.next_sibling()) {
        if (c.type() == pugi::node_element && std::string(c.name()) == "level") {
            level = c.attribute("id").as_int(-1);
            seen = true;
        } else if (c.type() == pugi::node_pcdata) {
            (seen ? after : before) += c.value();
        }
    }
    TnzCellRun run;
    std::istringstream b(before), a(after);
    std::string fid;
    if (!(b >> run.row >> run.count) || level < 0 || !(a >> fid)) throw Error("tnz: malformed <cell> (expected 'ROW COUNT <level id=…/>FID INC')");
    if (!(a >> run.increment)) run.increment = 0;
    run.level = level;
    size_t digits = 0;
    while (digits < fid.size() && std::isdigit(static_cast<unsigned char>(fid[digits]))) ++digits;
    if (digits == 0) throw Error("tnz: cell frame id '" + fid + "' has no number");
    if (digits > 6) throw Error("tnz: cell frame id '" + fid + "' is out of range");
    run.frame = std::stoi(fid.substr(0, digits));
    // Rows are allocated per run (TnzScene::exposure): refuse what no xsheet holds before that.
    if (run.row < 0 || run.count < 1) throw Error("tnz: <cell> at row " + std::to_string(run.row) + " with count " + std::to_string(run.count) + " is out of range");
    checkLimit("scene_rows", static_cast<std::int64_t>(run.row) + run.count, "tnz", "xsheet rows");
    if (std::abs(run.increment) > 1000) throw Error("tnz: <cell> increment " + std::to_string(run.increment) + " is out of range");
    run.suffix = fid.substr(digits);
    // The letters TFilePath::fidRegExpStr accepts at its most lenient: no separator, no digit.
    if (run.suffix.find_first_of("._ \\/:,;*?\"<>|0123456789") != std::string::npos) throw Error("tnz: cell frame id '" + fid + "' has an invalid letter");
    return run;
}

// A letter as element text ('&' is the one character a letter may hold that XML escapes).
std::string xmlText(const std::string& s)
{
    std::string out;
    for (char c : s) out += c == '&' ? std::string("&amp;") : std::string(1, c);
    return out;
}

pugi::xml_node columnsNode(pugi::xml_document& doc)
{
    return doc.child("tnz").child("xsheet").child("columns");
}

}  // namespace

const TnzLevel* TnzScene::level(int id) const
{
    for (const TnzLevel& l : levels)
        if (l.id == id) return &l;
    return nullptr;
}

std::vector<TnzExposure> TnzScene::exposure(int column) const
{
    std::vector<TnzExposure> rows;
    for (const TnzColumn& c : columns) {
        if (c.index != column) continue;
        for (const TnzCellRun& r : c.runs) {
            if (r.row + r.count > static_cast<int>(rows.size())) rows.resize(r.row + r.count);
            for (int k = 0; k < r.count; ++k) rows[r.row + k] = {r.level, r.frame + k * r.increment, k == 0 ? r.suffix : std::string()};
        }
    }
    return rows;
}

TnzScene readTnz(std::string_view xml)
{
    pugi::xml_document doc;
    const pugi::xml_parse_result res = doc.load_buffer(xml.data(), xml.size());
    if (!res) throw Error(std::string("tnz: malformed XML: ") + res.description() + " at byte " + std::to_string(res.offset));
    const pugi::xml_node root = doc.child("tnz");
    if (!root) throw Error("tnz: not an OpenToonz scene (no <tnz> element)");
    TnzScene s;
    s.version = root.attribute("version").as_string();
    s.frameCount = root.attribute("framecount").as_int(0);
    // Levels: every <level id=…> that carries content (a definition, not a reference).
    for (const pugi::xpath_node& xn : doc.select_nodes("//levelSet//level[@id]")) {
        const pugi::xml_node l = xn.node();
        if (!l.first_child()) continue;
        TnzLevel level;
        level.id = l.attribute("id").as_int();
        for (pugi::xml_node c = l.first_child(); c; c = c.next_sibling())
            if (c.type() == pugi::node_pcdata) level.name += trim(c.value());
        level.path = unquote(l.child("path").text().as_string());
        s.levels.push_back(level);
    }
    int index = 0;
    for (pugi::xml_node col = root.child("xsheet").child("columns").first_child(); col; col = col.next_sibling()) {
        if (col.type() != pugi::node_element) continue;
        ++index;
        if (std::string(col.name()) != "levelColumn") continue;
        TnzColumn c;
        c.index = index;
        for (pugi::xml_node cell = col.child("cells").child("cell"); cell; cell = cell.next_sibling("cell")) c.runs.push_back(parseCell(cell));
        s.columns.push_back(std::move(c));
    }
    return s;
}

// Runs of a column's rows: a hold (INC 0) or consecutive frames (INC 1) of one level; a lettered frame
// id alone, because OpenToonz gives a run's letter to its first row only.
std::vector<TnzCellRun> cellRuns(const std::vector<TnzExposure>& rows)
{
    std::vector<TnzCellRun> runs;
    auto joins = [&](size_t r, size_t next) { return rows[next].level == rows[r].level && rows[r].suffix.empty() && rows[next].suffix.empty(); };
    for (size_t r = 0; r < rows.size();) {
        if (rows[r].level < 0) { ++r; continue; }
        size_t n = 1;
        int inc = 0;
        if (r + 1 < rows.size() && joins(r, r + 1)) {
            if (rows[r + 1].frame == rows[r].frame) inc = 0;
            else if (rows[r + 1].frame == rows[r].frame + 1) inc = 1;
            else inc = -1;
        }
        if (inc >= 0)
            while (r + n < rows.size() && joins(r, r + n) && rows[r + n].frame == rows[r].frame + static_cast<int>(n) * inc) ++n;
        TnzCellRun run;
        run.row = static_cast<int>(r);
        run.count = static_cast<int>(n);
        run.level = rows[r].level;
        run.frame = rows[r].frame;
        run.suffix = rows[r].suffix;
        run.increment = std::max(inc, 0);
        runs.push_back(run);
        r += n;
    }
    return runs;
}

// The scene is edited as text, so that everything OpenToonz wrote stays byte for byte and what is
// new is laid out as OpenToonz's TOStream lays it out (tests/data/opentoonz/scenes, saved by
// OpenToonz 1.8): a tag and its text on lines of their own, two spaces per level, a space after each
// value, closing tags of a list one level too deep, attributes of child tags in single quotes.
std::string rewriteTnz(std::string_view xml, int column, const std::vector<TnzExposure>& rows, const std::map<int, std::string>& levelPaths)
{
    pugi::xml_document doc;
    const pugi::xml_parse_result res = doc.load_buffer(xml.data(), xml.size(), pugi::parse_default);
    if (!res) throw Error(std::string("tnz: malformed XML: ") + res.description());
    const pugi::xml_node root = doc.child("tnz");
    if (!root) throw Error("tnz: not an OpenToonz scene (no <tnz> element)");
    pugi::xml_node target;
    int index = 0;
    for (pugi::xml_node col = columnsNode(doc).first_child(); col; col = col.next_sibling()) {
        if (col.type() != pugi::node_element) continue;
        if (++index == column) target = col;
    }
    if (!target || std::string(target.name()) != "levelColumn") throw Error("tnz: column " + std::to_string(column) + " is not a level column");
    const std::string text(xml);
    struct Edit {
        size_t begin, end;
        std::string with;
    };
    std::vector<Edit> edits;
    auto tagStart = [&](const pugi::xml_node& n) { return static_cast<size_t>(n.offset_debug()) - 1; };  // at '<'
    auto indentBefore = [&](size_t at) {
        size_t b = at;
        while (b > 0 && (text[b - 1] == ' ' || text[b - 1] == '\t')) --b;
        return text.substr(b, at - b);
    };
    // The cells.
    const std::vector<TnzCellRun> runs = cellRuns(rows);
    const pugi::xml_node cells = target.child("cells");
    std::string indent;
    size_t begin, end;
    if (cells) {
        begin = tagStart(cells);
        indent = indentBefore(begin);
        const size_t selfClosing = text.find('>', begin);
        if (selfClosing != std::string::npos && text[selfClosing - 1] == '/') end = selfClosing + 1;
        else {
            const size_t close = text.find("</cells>", begin);
            if (close == std::string::npos) throw Error("tnz: column " + std::to_string(column) + ": <cells> is not closed");
            end = close + 8;
        }
    } else {  // a column without cells: they go first inside it
        const size_t open = text.find('>', tagStart(target));
        begin = end = open + 1;
        indent = indentBefore(tagStart(target)) + "  ";
    }
    std::string block = cells ? "" : "\n" + indent;
    block += "<cells>\n";
    for (const TnzCellRun& r : runs) {
        char fid[16];
        std::snprintf(fid, sizeof fid, "%04d", r.frame);
        block += indent + "  <cell>\n" + indent + "    " + std::to_string(r.row) + " " + std::to_string(r.count) + " <level id='" +
                 std::to_string(r.level) + "'/>" + fid + xmlText(r.suffix) + " " + std::to_string(r.increment) + " \n" + indent + "  </cell>\n";
    }
    block += indent + "  </cells>";
    edits.push_back({begin, end, block});
    // Level paths: the quoted text of the level's <path>.
    for (const auto& [id, path] : levelPaths)
        for (const pugi::xpath_node& xn : doc.select_nodes("//levelSet//level[@id]")) {
            const pugi::xml_node l = xn.node();
            const pugi::xml_node p = l.child("path");
            if (l.attribute("id").as_int() != id || !p) continue;
            const size_t open = text.find('>', tagStart(p)) + 1, close = text.find("</path>", open);
            if (close == std::string::npos) throw Error("tnz: level " + std::to_string(id) + ": <path> is not closed");
            const std::string inside = text.substr(open, close - open);
            const size_t first = inside.find_first_not_of(" \t\r\n"), last = inside.find_last_not_of(" \t\r\n");
            const size_t a = first == std::string::npos ? open : open + first, b = last == std::string::npos ? open : open + last + 1;
            edits.push_back({a, b, "\"" + path + "\""});
        }
    // framecount, grown to fit.
    const int frameCount = std::max(root.attribute("framecount").as_int(0), static_cast<int>(rows.size()));
    const size_t rootAt = tagStart(root), rootEnd = text.find('>', rootAt);
    const size_t fc = text.find("framecount=", rootAt);
    if (fc != std::string::npos && fc < rootEnd) {
        const char q = text[fc + 11];
        const size_t close = text.find(q, fc + 12);
        edits.push_back({fc + 12, close, std::to_string(frameCount)});
    } else {
        edits.push_back({rootAt + 4, rootAt + 4, " framecount=\"" + std::to_string(frameCount) + "\""});
    }
    std::sort(edits.begin(), edits.end(), [](const Edit& x, const Edit& y) { return x.begin > y.begin; });
    std::string out = text;
    for (const Edit& e : edits) out.replace(e.begin, e.end - e.begin, e.with);
    return out;
}

}  // namespace toonalgo
