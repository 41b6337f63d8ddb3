// CSS style sheets of SVG <style> elements (CSS 2.1 selectors §5, cascade §6.4), as SVG readers
// need them: rules whose declarations apply to elements they select, in cascade order.
//
// Selectors: type, universal, .class, #id, [attr], [attr=value] (also ~= |= ^= $= *=), compounds of
// them, descendant (space) and child (>) combinators, grouped with commas. Others (pseudo-classes,
// sibling combinators) never match: a rule for a hover state must not paint the drawing.
// Specificity (ids, classes and attributes, types), then source order, decide between rules;
// !important declarations win over normal ones. @-rules (@media, @font-face, …) are skipped.
#pragma once

#include <pugixml.hpp>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace toonalgo::detail {

struct CssDeclaration {
    std::string property, value;
    bool important = false;
};

class StyleSheet {
public:
    // Appends the rules of one <style> element's text (comments and @-rules skipped).
    void add(std::string_view css);
    bool empty() const { return rules_.empty(); }
    // The declarations of every rule selecting `el`, lowest priority first (apply in order; a later
    // one overrides). !important ones come in `important`, also in order.
    void matching(const pugi::xml_node& el, std::vector<CssDeclaration>& normal, std::vector<CssDeclaration>& important) const;

    struct Simple {
        enum Kind { Type, Class, Id, Attribute, Never } kind = Type;
        std::string name, op, value;  // Attribute: name, "" (present) or = ~= |= ^= $= *=, value
    };
    struct Compound {
        std::vector<Simple> parts;  // empty: universal
        char combinator = ' ';     // how it relates to the compound on its left: ' ' descendant, '>' child
    };
    struct Selector {
        std::vector<Compound> compounds;  // left to right
        int ids = 0, classes = 0, types = 0;
    };

private:
    struct Rule {
        Selector selector;
        size_t order = 0;
        std::vector<CssDeclaration> declarations;
    };
    std::vector<Rule> rules_;
};

// "a: b; c: d !important" (a style attribute's text, a rule's block) → declarations, names lower-cased.
std::vector<CssDeclaration> parseDeclarations(std::string_view text);

}  // namespace toonalgo::detail
