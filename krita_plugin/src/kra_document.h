// Internal: the state of a KraDocument shared by its stages (kra.cpp: the archive, maindoc.xml and the
// layer tree; kra_paint_layers.cpp: pixel layers and their keyframes; kra_add_layers.cpp: new layers).
#pragma once

#include "toonalgo/krita/kra.h"

#include <pugixml.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace toonalgo {

struct KraDocument::Impl {
    std::map<std::string, std::string> entries;
    std::vector<std::string> order;  // entry order as read (mimetype first)
    pugi::xml_document maindoc;
    std::string source;

    pugi::xml_node image() const { return maindoc.child("DOC").child("IMAGE"); }
    std::string layerEntry(const std::string& file) const { return std::string(image().attribute("name").as_string()) + "/layers/" + file; }
    void saveMaindoc()
    {
        std::ostringstream out;
        maindoc.save(out, " ", pugi::format_default, pugi::encoding_utf8);
        entries["maindoc.xml"] = out.str();
    }
    // The colour profile a new paint layer carries: Krita will not open a paint layer without its
    // <file>.icc (it waits on a dialog). Taken from the document (its own profile or another layer's).
    std::string profile() const
    {
        const std::string base = std::string(image().attribute("name").as_string());
        const auto doc = entries.find(base + "/annotations/icc");
        if (doc != entries.end()) return doc->second;
        for (const auto& [name, bytes] : entries)
            if (name.size() > 4 && name.compare(name.size() - 4, 4, ".icc") == 0) return bytes;
        return {};
    }
    void put(const std::string& name, std::string bytes)
    {
        if (!entries.count(name)) order.push_back(name);
        entries[name] = std::move(bytes);
    }
};

namespace kra_detail {

// The layers under `layers`, depth first, each name prefixed by its groups' ("group/layer").
void collect(const pugi::xml_node& layers, const std::string& prefix, std::vector<KraLayer>& out);
// The <layer> node of the layer named `name` (a group path as collect gives it), or an empty node.
pugi::xml_node findLayerNode(pugi::xml_node layers, const std::string& name);
// A fresh random uuid in Krita's braces form.
std::string uuid();

}  // namespace kra_detail

}  // namespace toonalgo
