// toonalgo/io/xml_depth.h — the element nesting of a parsed XML document, checked against the
// xml_depth limit (toonalgo/core/limits.h) before a recursive walk over it can exhaust the stack.
// Header-only, for the readers built on pugixml (SVG, maindoc.xml of .kra).
#pragma once
#include "toonalgo/core/limits.h"

#include <pugixml.hpp>

#include <string>

namespace toonalgo {

// Throws Error "<where>: XML nesting depth N exceeds the limit …" when the document is nested deeper.
inline void checkXmlDepth(const pugi::xml_node& root, const std::string& where)
{
    struct Deepest : pugi::xml_tree_walker {
        int deepest = 1;  // the root alone
        bool for_each(pugi::xml_node& n) override
        {
            if (n.type() == pugi::node_element && depth() + 2 > deepest) deepest = depth() + 2;  // depth() is 0 below the root
            return true;
        }
    } walker;
    pugi::xml_node r = root;
    r.traverse(walker);  // pugixml walks iteratively, whatever the depth
    checkLimit("xml_depth", walker.deepest, where, "XML nesting depth (elements from the root down)");
}

}  // namespace toonalgo
