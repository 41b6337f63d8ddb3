// toonalgo/opentoonz/tpl.h — OpenToonz palettes (.tpl, XML; ../shared/docs/opentoonz-scene.md).
//
// <palette name=…> [<version>71 0</version>] <styles><style>[_flags] ["|global"]name TAG params…</style>…</styles>
// <stylepages><page><name>…</name><indices>…</indices></page>…</stylepages> and optional elements
// (shortcuts, refImgPath, animation, lock), which are kept verbatim through a read → write round trip.
#pragma once

#include "toonalgo/core/color.h"

#include <string>
#include <string_view>
#include <vector>

namespace toonalgo {

struct TplStyle {
    std::string flags;                // "_1" etc. (edit flags), empty when none
    std::string globalName;           // without the leading '|', empty when none
    std::string name;
    int tagId = 3;                    // 3: solid colour
    std::vector<std::string> params;  // everything after the tag id, as written
    bool hasColor() const { return tagId == 3 && params.size() >= 4; }
    Rgba color() const;               // solid colours: r g b a of the params
};

struct TplPage {
    std::string name;
    std::vector<int> indices;  // into styles
};

struct TplPalette {
    std::string name;
    std::string version;  // "71 0", empty when absent
    std::vector<TplStyle> styles;
    std::vector<TplPage> pages;
    std::vector<std::string> extra;  // other child elements, verbatim XML
};

TplPalette readTpl(std::string_view xml);
std::string writeTpl(const TplPalette& palette);

}  // namespace toonalgo
