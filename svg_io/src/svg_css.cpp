// CSS in SVG <style> elements (see svg_css.h).
#include "svg_css.h"
#include "svg_values.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <sstream>
#include <tuple>

namespace toonalgo::detail {
namespace {

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

std::string withoutComments(std::string_view css)
{
    std::string out;
    for (size_t i = 0; i < css.size();) {
        if (css.compare(i, 2, "/*") == 0) {
            const size_t end = css.find("*/", i + 2);
            i = end == std::string_view::npos ? css.size() : end + 2;
            out += ' ';
        } else if (css.compare(i, 4, "<!--") == 0 || css.compare(i, 3, "-->") == 0) {  // old HTML hiding
            i += css[i] == '<' ? 4 : 3;
        } else {
            out += css[i++];
        }
    }
    return out;
}

bool isNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || static_cast<unsigned char>(c) >= 0x80 || c == '\\'; }

// One selector of a group; Never parts for what is not supported.
StyleSheet::Selector parseSelector(const std::string& text)
{
    StyleSheet::Selector sel;
    StyleSheet::Compound current;
    bool haveCompound = false;
    char pending = ' ';
    size_t i = 0;
    auto name = [&] {
        std::string n;
        while (i < text.size() && isNameChar(text[i])) {
            if (text[i] == '\\' && i + 1 < text.size()) ++i;  // an escaped character
            n += text[i++];
        }
        return n;
    };
    auto finish = [&] {
        if (!haveCompound) return;
        current.combinator = pending;
        sel.compounds.push_back(current);
        current = {};
        haveCompound = false;
        pending = ' ';
    };
    while (i < text.size()) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            finish();
            ++i;
        } else if (c == '>' || c == '+' || c == '~') {
            finish();
            pending = c == '>' ? '>' : '!';  // sibling combinators: unsupported
            ++i;
        } else if (c == '*') {
            haveCompound = true;
            ++i;
        } else if (c == '.' || c == '#') {
            ++i;
            StyleSheet::Simple s;
            s.kind = c == '.' ? StyleSheet::Simple::Class : StyleSheet::Simple::Id;
            s.name = name();
            (c == '.' ? sel.classes : sel.ids) += 1;
            current.parts.push_back(s);
            haveCompound = true;
        } else if (c == '[') {
            const size_t close = text.find(']', i);
            const std::string inside = text.substr(i + 1, close == std::string::npos ? std::string::npos : close - i - 1);
            i = close == std::string::npos ? text.size() : close + 1;
            StyleSheet::Simple s;
            s.kind = StyleSheet::Simple::Attribute;
            const size_t eq = inside.find('=');
            if (eq == std::string::npos) s.name = trim(inside);
            else {
                size_t opStart = eq;
                if (eq > 0 && std::strchr("~|^$*", inside[eq - 1])) --opStart;
                s.name = trim(inside.substr(0, opStart));
                s.op = inside.substr(opStart, eq + 1 - opStart);
                std::string v = trim(inside.substr(eq + 1));
                if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) v = v.substr(1, v.size() - 2);
                s.value = v;
            }
            sel.classes += 1;
            current.parts.push_back(s);
            haveCompound = true;
        } else if (c == ':') {  // pseudo-classes and elements: never match
            ++i;
            if (i < text.size() && text[i] == ':') ++i;
            name();
            if (i < text.size() && text[i] == '(') {
                const size_t close = text.find(')', i);
                i = close == std::string::npos ? text.size() : close + 1;
            }
            StyleSheet::Simple s;
            s.kind = StyleSheet::Simple::Never;
            current.parts.push_back(s);
            sel.classes += 1;
            haveCompound = true;
        } else if (isNameChar(c)) {
            StyleSheet::Simple s;
            s.kind = StyleSheet::Simple::Type;
            s.name = name();
            if (i < text.size() && text[i] == '|') {  // a namespace prefix (svg|path): the local name counts
                ++i;
                s.name = name();
            }
            sel.types += 1;
            current.parts.push_back(s);
            haveCompound = true;
        } else {
            StyleSheet::Simple s;  // anything else: the selector is invalid and matches nothing
            s.kind = StyleSheet::Simple::Never;
            current.parts.push_back(s);
            haveCompound = true;
            ++i;
        }
    }
    finish();
    if (!sel.compounds.empty() && sel.compounds.front().combinator != ' ') sel.compounds.clear();  // "> a": invalid
    return sel;
}

bool hasWord(const std::string& list, const std::string& word)
{
    std::istringstream in(list);
    std::string w;
    while (in >> w)
        if (w == word) return true;
    return false;
}

bool matchesCompound(const StyleSheet::Compound& c, const pugi::xml_node& el)
{
    if (el.type() != pugi::node_element) return false;
    for (const StyleSheet::Simple& s : c.parts) {
        switch (s.kind) {
        case StyleSheet::Simple::Never: return false;
        case StyleSheet::Simple::Type:
            if (localName(el.name()) != s.name) return false;
            break;
        case StyleSheet::Simple::Class:
            if (!hasWord(el.attribute("class").as_string(), s.name)) return false;
            break;
        case StyleSheet::Simple::Id:
            if (s.name != el.attribute("id").as_string()) return false;
            break;
        case StyleSheet::Simple::Attribute: {
            const pugi::xml_attribute a = el.attribute(s.name.c_str());
            if (!a) return false;
            const std::string v = a.value();
            if (s.op.empty()) break;
            const bool ok = s.op == "=" ? v == s.value
                            : s.op == "~=" ? hasWord(v, s.value)
                            : s.op == "|=" ? (v == s.value || v.rfind(s.value + "-", 0) == 0)
                            : s.op == "^=" ? (!s.value.empty() && v.rfind(s.value, 0) == 0)
                            : s.op == "$=" ? (!s.value.empty() && v.size() >= s.value.size() && v.compare(v.size() - s.value.size(), s.value.size(), s.value) == 0)
                            : s.op == "*=" ? (!s.value.empty() && v.find(s.value) != std::string::npos)
                                           : false;
            if (!ok) return false;
            break;
        }
        }
    }
    return true;
}

// Right to left: compound k at `el`, the ones before it at ancestors as the combinators say.
bool matchesFrom(const StyleSheet::Selector& s, int k, const pugi::xml_node& el)
{
    if (!matchesCompound(s.compounds[static_cast<size_t>(k)], el)) return false;
    if (k == 0) return true;
    const char combinator = s.compounds[static_cast<size_t>(k)].combinator;
    if (combinator == '>') return matchesFrom(s, k - 1, el.parent());
    if (combinator != ' ') return false;
    for (pugi::xml_node a = el.parent(); a && a.type() == pugi::node_element; a = a.parent())
        if (matchesFrom(s, k - 1, a)) return true;
    return false;
}

}  // namespace

std::vector<CssDeclaration> parseDeclarations(std::string_view text)
{
    std::vector<CssDeclaration> out;
    const std::string t = withoutComments(text);
    std::stringstream ss(t);
    std::string decl;
    while (std::getline(ss, decl, ';')) {
        const size_t colon = decl.find(':');
        if (colon == std::string::npos) continue;
        CssDeclaration d;
        d.property = lower(trim(decl.substr(0, colon)));
        d.value = trim(decl.substr(colon + 1));
        const std::string lv = lower(d.value);
        const size_t bang = lv.rfind('!');
        if (bang != std::string::npos && trim(lv.substr(bang + 1)) == "important") {
            d.important = true;
            d.value = trim(d.value.substr(0, bang));
        }
        if (!d.property.empty()) out.push_back(std::move(d));
    }
    return out;
}

void StyleSheet::add(std::string_view cssText)
{
    const std::string css = withoutComments(cssText);
    size_t i = 0;
    while (i < css.size()) {
        while (i < css.size() && std::isspace(static_cast<unsigned char>(css[i]))) ++i;
        if (i >= css.size()) break;
        if (css[i] == '@') {  // an @-rule: to its ';' or past its block
            const size_t semi = css.find(';', i), open = css.find('{', i);
            if (open == std::string::npos || (semi != std::string::npos && semi < open)) {
                i = semi == std::string::npos ? css.size() : semi + 1;
                continue;
            }
            int depth = 0;
            for (i = open; i < css.size(); ++i) {
                if (css[i] == '{') ++depth;
                else if (css[i] == '}' && --depth == 0) break;
            }
            ++i;
            continue;
        }
        const size_t open = css.find('{', i);
        if (open == std::string::npos) break;
        const size_t close = css.find('}', open);
        const std::string selectors = css.substr(i, open - i);
        const std::string block = css.substr(open + 1, (close == std::string::npos ? css.size() : close) - open - 1);
        i = close == std::string::npos ? css.size() : close + 1;
        const std::vector<CssDeclaration> decls = parseDeclarations(block);
        std::stringstream group(selectors);
        std::string one;
        while (std::getline(group, one, ',')) {
            Rule r;
            r.selector = parseSelector(trim(one));
            if (r.selector.compounds.empty()) continue;
            r.order = rules_.size();
            r.declarations = decls;
            rules_.push_back(std::move(r));
        }
    }
}

void StyleSheet::matching(const pugi::xml_node& el, std::vector<CssDeclaration>& normal, std::vector<CssDeclaration>& important) const
{
    std::vector<const Rule*> hits;
    for (const Rule& r : rules_)
        if (matchesFrom(r.selector, static_cast<int>(r.selector.compounds.size()) - 1, el)) hits.push_back(&r);
    std::stable_sort(hits.begin(), hits.end(), [](const Rule* a, const Rule* b) {
        const auto ka = std::make_tuple(a->selector.ids, a->selector.classes, a->selector.types, a->order);
        const auto kb = std::make_tuple(b->selector.ids, b->selector.classes, b->selector.types, b->order);
        return ka < kb;
    });
    for (const Rule* r : hits)
        for (const CssDeclaration& d : r->declarations) (d.important ? important : normal).push_back(d);
}

}  // namespace toonalgo::detail
