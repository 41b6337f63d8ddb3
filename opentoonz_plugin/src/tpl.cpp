// .tpl palettes: read and write (see tpl.h).
#include "toonalgo/opentoonz/tpl.h"

#include "toonalgo/core/error.h"

#include <pugixml.hpp>

#include <cctype>
#include <sstream>

namespace toonalgo {
namespace {

// Tokens of a style's text: quoted strings (which may touch the next token, as in "|g"name) or words.
std::vector<std::string> tokens(const std::string& text)
{
    std::vector<std::string> out;
    size_t i = 0;
    while (i < text.size()) {
        if (std::isspace(static_cast<unsigned char>(text[i]))) { ++i; continue; }
        std::string t;
        if (text[i] == '"') {
            const size_t close = text.find('"', i + 1);
            if (close == std::string::npos) throw Error("tpl: unterminated quote in style '" + text + "'");
            t = "\"" + text.substr(i + 1, close - i - 1);  // keep a marker that it was quoted
            i = close + 1;
        } else {
            while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i])) && text[i] != '"') t += text[i++];
        }
        out.push_back(t);
    }
    return out;
}

std::string quoteIfNeeded(const std::string& s)
{
    bool plain = !s.empty();
    for (unsigned char c : s) plain = plain && !std::isspace(c) && c != '"';
    return plain ? s : "\"" + s + "\"";
}

}  // namespace

Rgba TplStyle::color() const
{
    if (!hasColor()) return {0, 0, 0, 1};
    auto v = [&](int k) { return std::stod(params[k]) / 255.0; };
    return {v(0), v(1), v(2), v(3)};
}

TplPalette readTpl(std::string_view xml)
{
    pugi::xml_document doc;
    const pugi::xml_parse_result res = doc.load_buffer(xml.data(), xml.size());
    if (!res) throw Error(std::string("tpl: malformed XML: ") + res.description() + " at byte " + std::to_string(res.offset));
    const pugi::xml_node root = doc.child("palette");
    if (!root) throw Error("tpl: not an OpenToonz palette (no <palette> element)");
    TplPalette p;
    p.name = root.attribute("name").as_string();
    for (pugi::xml_node child = root.first_child(); child; child = child.next_sibling()) {
        const std::string tag = child.name();
        if (tag == "version") {
            std::istringstream in(child.text().as_string());
            std::string a, b;
            in >> a >> b;
            p.version = a + (b.empty() ? "" : " " + b);
        } else if (tag == "styles") {
            for (pugi::xml_node st = child.child("style"); st; st = st.next_sibling("style")) {
                const std::vector<std::string> t = tokens(st.text().as_string());
                TplStyle s;
                size_t k = 0;
                if (k < t.size() && t[k].size() > 1 && t[k][0] == '_') s.flags = t[k++];
                if (k < t.size() && t[k].rfind("\"|", 0) == 0) s.globalName = t[k++].substr(2);
                if (k >= t.size()) throw Error("tpl: style " + std::to_string(p.styles.size()) + " has no name");
                s.name = t[k][0] == '"' ? t[k].substr(1) : t[k];
                ++k;
                if (k >= t.size()) throw Error("tpl: style '" + s.name + "' has no tag id");
                try {
                    s.tagId = std::stoi(t[k++]);
                } catch (const std::exception&) {
                    throw Error("tpl: style '" + s.name + "': the tag id is not a number");
                }
                for (; k < t.size(); ++k) s.params.push_back(t[k][0] == '"' ? t[k].substr(1) : t[k]);
                p.styles.push_back(std::move(s));
            }
        } else if (tag == "stylepages") {
            for (pugi::xml_node pg = child.child("page"); pg; pg = pg.next_sibling("page")) {
                TplPage page;
                std::istringstream name(pg.child("name").text().as_string());
                std::string word;
                while (name >> word) page.name += (page.name.empty() ? "" : " ") + word;
                std::istringstream idx(pg.child("indices").text().as_string());
                int i;
                while (idx >> i) page.indices.push_back(i);
                p.pages.push_back(std::move(page));
            }
        } else if (child.type() == pugi::node_element) {
            std::ostringstream raw;
            child.print(raw, "  ", pugi::format_raw);
            p.extra.push_back(raw.str());
        }
    }
    return p;
}

std::string writeTpl(const TplPalette& p)
{
    pugi::xml_document doc;
    pugi::xml_node root = doc.append_child("palette");
    root.append_attribute("name") = p.name.c_str();
    if (!p.version.empty()) root.append_child("version").text() = p.version.c_str();
    pugi::xml_node styles = root.append_child("styles");
    for (const TplStyle& s : p.styles) {
        std::string text = (s.flags.empty() ? "" : s.flags + " ") + (s.globalName.empty() ? "" : "\"|" + s.globalName + "\"") +
                           quoteIfNeeded(s.name) + " " + std::to_string(s.tagId);
        for (const std::string& prm : s.params) text += " " + quoteIfNeeded(prm);
        styles.append_child("style").text() = (text + " ").c_str();
    }
    pugi::xml_node pages = root.append_child("stylepages");
    for (const TplPage& pg : p.pages) {
        pugi::xml_node page = pages.append_child("page");
        page.append_child("name").text() = (pg.name + " ").c_str();
        std::string idx;
        for (int i : pg.indices) idx += std::to_string(i) + " ";
        page.append_child("indices").text() = idx.c_str();
    }
    for (const std::string& raw : p.extra) {
        pugi::xml_document frag;
        if (frag.load_string(raw.c_str())) root.append_copy(frag.first_child());
    }
    std::ostringstream out;
    doc.save(out, "  ", pugi::format_indent | pugi::format_no_declaration);
    return out.str();
}

}  // namespace toonalgo
