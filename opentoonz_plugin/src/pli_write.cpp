// .pli writer, version 71.0 (see pli.h and ../shared/docs/opentoonz-pli.md).
#include "pli_writer.h"
#include "pli_encoding.h"

#include "toonalgo/core/error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace toonalgo {

using namespace pli_encoding;

std::string PliWriter::write(const PliLevel& level)
{
    level_ = &level;
    out_ = "PLIM";
    // 120.0 when the level came as 120 (its frames may carry AUTOCLOSE tags), else 71.0 (§3).
    const bool v120 = level.framesCopyable() && level.versionMajor >= 120;
    out_ += static_cast<char>(v120 ? 120 : 71);
    out_ += static_cast<char>(0);
    putString("ToonAlgo");
    putU32(0);  // file length: readers ignore it
    putU16(static_cast<unsigned>(level.frames.size()));
    out_ += static_cast<char>(2);  // s
    out_ += static_cast<char>(1);  // i   autoclose 1.15 (§3)
    out_ += static_cast<char>(15); // d
    width_ = 2;
    palette(level);
    for (const PliFrame& f : level.frames) {
        const bool raw = !f.modified && f.rawEnd > f.rawBegin && f.rawEnd <= level.source.size();
        if (raw && level.framesCopyable()) copyFrame(level.source, f);
        else if (raw && level.framesTranscodable()) transcodeFrame(level, f);
        else frame(f);
    }
    out_ += static_cast<char>(0);  // END_CNTRL
    return out_;
}

void PliWriter::putU16(unsigned v)
{
    out_ += static_cast<char>(v & 0xff);
    out_ += static_cast<char>((v >> 8) & 0xff);
}

void PliWriter::putU32(unsigned long v)
{
    for (int k = 0; k < 4; ++k) out_ += static_cast<char>((v >> (8 * k)) & 0xff);
}

void PliWriter::putString(const std::string& s)
{
    putU16(static_cast<unsigned>(s.size()));
    out_ += s;
}

void PliWriter::setWidth(int w)
{
    if (w == width_) return;
    out_ += static_cast<char>(w == 1 ? 1 : w == 2 ? 2 : 3);  // SET_DATA_8/16/32, no payload
    width_ = w;
}

// Tag header (§2) + payload; returns the tag's offset.
size_t PliWriter::tag(unsigned type, const std::string& payload)
{
    const size_t at = out_.size();
    const size_t len = payload.size();
    const unsigned code = len == 0 ? 0 : len < 256 ? 1 : len < 65535 ? 2 : 3;
    out_ += static_cast<char>((code << 6) | type);
    if (code == 1) out_ += static_cast<char>(len);
    else if (code == 2) putU16(static_cast<unsigned>(len));
    else if (code == 3) putU32(len);
    out_ += payload;
    return at;
}

// The stroke's own palette style when it came from a level and kept its colour (a style without a
// colour — a texture, a brush — is read as the default ink), else −1.
int PliWriter::ownStyle(const Stroke& s) const
{
    auto ps = s.properties.find("pli_style");
    if (ps == s.properties.end()) return -1;
    const int id = std::atoi(ps->second.c_str());
    auto st = styleById_.find(id);
    if (id == 0 || (st != styleById_.end() && (s.color.empty() || (st->second.hasColor && formatColor(st->second.color) == s.color))))
        return id;
    return -1;
}

void PliWriter::palette(const PliLevel& level)
{
    // Styles: the level's own, then one per stroke colour not among them.
    std::vector<PliStyle> styles = level.styles;
    int nextId = 1;
    for (const PliStyle& s : styles) nextId = std::max(nextId, s.id + 1);
    for (const PliStyle& s : styles) styleById_[s.id] = s;
    for (const PliFrame& f : level.frames)
        for (const Stroke& st : f.drawing.strokes()) {
            const std::string c = st.color.empty() ? "#000000" : st.color;
            if (styleOf_.count(c) || ownStyle(st) >= 0) continue;
            auto known = std::find_if(styles.begin(), styles.end(), [&](const PliStyle& s) { return s.hasColor && formatColor(s.color) == c; });
            if (known != styles.end()) { styleOf_[c] = known->id; continue; }
            PliStyle s;
            s.id = nextId++;
            s.name = "color_" + std::to_string(s.id);
            s.tagId = 3;
            s.color = parseColor(c).value_or(Rgba{0, 0, 0, 1});
            s.hasColor = true;
            styles.push_back(s);
            styleOf_[c] = s.id;
        }
    for (const PliStyle& s : styles) {
        if (s.hasColor) styleOf_.emplace(formatColor(s.color), s.id);
        styleById_[s.id] = s;
    }
    std::vector<size_t> children;
    std::string pages;
    putU16To(pages, 0);
    putU16To(pages, 0);
    const std::vector<std::string> pageNames = level.pageNames.empty() ? std::vector<std::string>{"colors"} : level.pageNames;
    for (const std::string& name : pageNames) {
        pages += static_cast<char>(6);
        putStringTo(pages, name);
    }
    children.push_back(tag(20, pages));  // STYLE id 0: the page names
    for (const PliStyle& s : styles) {
        // A style on a page the palette lacks (levels before 5.6 have none) goes to the first;
        // 65535 (on no page) stays.
        const unsigned page = s.page == 65535 || (s.page >= 0 && s.page < static_cast<int>(pageNames.size())) ? static_cast<unsigned>(s.page) : 0u;
        std::string p;
        putU16To(p, static_cast<unsigned>(s.id));
        putU16To(p, page);
        if (!s.params.empty()) {  // as read: textures, flags and all
            children.push_back(tag(20, p + s.params));
            continue;
        }
        p += static_cast<char>(6);
        putStringTo(p, s.name.empty() ? "color_" + std::to_string(s.id) : s.name);
        p += static_cast<char>(2);
        fixedFloat(p, 3);  // solid colour
        for (double c : {s.color.r, s.color.g, s.color.b, s.color.a}) {
            p += static_cast<char>(1);
            p += static_cast<char>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
        }
        children.push_back(tag(20, p));
    }
    group(5, children);
}

size_t PliWriter::group(unsigned type, const std::vector<size_t>& children)
{
    unsigned long maxOffset = 0;
    for (size_t c : children) maxOffset = std::max<unsigned long>(maxOffset, c);
    setWidth(std::max(width_, widthForUnsigned(maxOffset)));
    std::string p;
    p += static_cast<char>(type);
    for (size_t c : children) udyn(p, c, width_);
    return tag(14, p);
}

// A stroke as a THICK_QUADRATIC_CHAIN (or LOOP). A stroke read from a level comes back as the chain
// it was flattened from (its vertices' w known: chainFromParameters), any other is fitted within
// the fit tolerance. Returns the tag's offset; `chain` receives the chain (its vertex parameters
// carry fill data onto it).
size_t PliWriter::chain(const Stroke& s, const std::vector<double>* sourceW, int sourceQuadratics, bool regionGrid, ThickQuadraticChain& c)
{
    std::vector<double> half(s.width.size());
    for (size_t i = 0; i < half.size(); ++i) half[i] = 0.5 * s.width[i];
    if (sourceW) {
        std::vector<double> g;
        for (double w : *sourceW) g.push_back(w * sourceQuadratics);
        if (s.closed) g.push_back(sourceQuadratics);
        c = chainFromParameters(s.points, half, s.closed, g);
    } else {
        c = fitThickQuadratics(s.points, half, s.closed, opt_.fitTolerance);
    }
    // Quantise absolute points once; deltas come from the quantised points (no drift). Written at
    // precision 16384 as OpenToonz writes; with `regionGrid` (new strokes of a frame without fill
    // data) on its region grid of 1/128 unit: OpenToonz truncates every control point of a stroke
    // to that grid when it computes the regions of such a frame on load (tcomputeregions.cpp
    // roundStroke, REGION_COMPUTING_PRECISION), so points off it would move; its own drawings lie
    // on it. A frame with fill data is loaded as written; a chain recovered from a level keeps its
    // points as they were.
    const double scale = 16384, grid = !sourceW && regionGrid ? 128 : scale;
    std::vector<std::pair<long, long>> q;  // control points: vertex, middle, vertex, …
    std::vector<double> thick;
    for (size_t i = 0; i < c.points.size(); ++i) {
        const Vec2 u = toUnits(c.points[i]) * grid;
        const long step = static_cast<long>(scale / grid);
        q.emplace_back(std::lround(u.x()) * step, std::lround(u.y()) * step);
        thick.push_back(c.thickness[i] / k_);
    }
    long maxAbs = std::max(std::labs(q[0].first), std::labs(q[0].second));
    for (size_t i = 1; i < q.size(); ++i)
        maxAbs = std::max({maxAbs, std::labs(q[i].first - q[i - 1].first), std::labs(q[i].second - q[i - 1].second)});
    setWidth(widthFor(maxAbs));
    return tag(s.closed ? 23 : 10, chainPayload(q, thick, width_));
}

// Fill data in polyline parameters (w = vertex parameter / segments, as transferFills gives it) on
// the chains written: w = g / m at the same place.
std::vector<PliFillBranch> PliWriter::onChains(std::vector<PliFillBranch> fills, const StrokeGraph& g, const std::vector<ThickQuadraticChain>& chains)
{
    for (PliFillBranch& b : fills) {
        if (b.stroke < 0 || b.stroke >= static_cast<long>(chains.size()) || b.w == 0.0 || b.w == 1.0) continue;
        const Stroke& s = g.stroke(static_cast<int>(b.stroke));
        const std::vector<double>& vp = chains[static_cast<size_t>(b.stroke)].vertexParameter;
        const int segments = s.closed ? s.size() : s.size() - 1;
        const double v = std::clamp(b.w * segments, 0.0, static_cast<double>(segments));
        const int k = std::min(static_cast<int>(v), segments - 1);
        const double gAt = vp[k] + (v - k) * (vp[k + 1] - vp[k]);
        b.w = std::clamp(gAt / chains[static_cast<size_t>(b.stroke)].quadratics(), 1e-9, 1 - 1e-9);
    }
    return fills;
}

// A frame's fill regions after its strokes, at a width that holds every index (autoclose strokes
// have indices of −10⁶ and more). Computed ones must name the frame's strokes in its load order;
// read ones are written as they were (OpenToonz ignores branches on strokes it lacks).
size_t PliWriter::fillTag(const PliFrame& f, const std::vector<PliFillBranch>& fills, bool computed)
{
    long maxAbs = 0;
    unsigned long maxNext = 0;
    for (const PliFillBranch& b : fills) {
        if (computed && b.stroke >= f.drawing.strokeCount())
            throw Error("pli: frame " + std::to_string(f.number) + ": a fill region names stroke " + std::to_string(b.stroke) + " of " +
                        std::to_string(f.drawing.strokeCount()));
        if (computed && b.next >= fills.size() && b.next != 0xffffffffUL)
            throw Error("pli: frame " + std::to_string(f.number) + ": a fill branch links to branch " + std::to_string(b.next) + " of " +
                        std::to_string(fills.size()));
        maxAbs = std::max({maxAbs, std::labs(b.stroke), std::labs(b.intersection)});
        maxNext = std::max(maxNext, b.next);
    }
    setWidth(std::max({width_, widthFor(maxAbs), widthForUnsigned(maxNext)}));
    return tag(21, fillPayload(fills, width_));
}

void PliWriter::frame(const PliFrame& f)
{
    tag(22, frameHeader(f));     // IMAGE_BEGIN
    out_ += static_cast<char>(2);  // the SET_DATA byte readers of 6.6–150 skip (§4)
    width_ = 2;
    std::vector<size_t> objects;
    std::string prec;
    sdyn(prec, 16384, 2);
    objects.push_back(tag(25, prec));  // PRECISION_SCALE
    int current = -1;
    const StrokeGraph& g = f.drawing;
    // The stroke's own palette style when it came from a level and kept its colour, else by colour.
    auto styleOf = [&](const Stroke& s) {
        const int own = ownStyle(s);
        return own >= 0 ? own : styleOf_.at(s.color.empty() ? "#000000" : s.color);
    };
    // COLOR before each change of style — inside groups too, as OpenToonz writes them.
    auto colorTag = [&](const Stroke& s, std::vector<size_t>& into) {
        const int style = styleOf(s);
        if (style == current) return;
        setWidth(std::max(width_, widthForUnsigned(static_cast<unsigned long>(style))));
        std::string c;
        c += static_cast<char>(1);
        c += static_cast<char>(3);
        udyn(c, static_cast<unsigned long>(style), width_);
        into.push_back(tag(17, c));
        current = style;
    };
    // A frame read from a level gets its chains back (its fill data names their w as it is); the
    // strokes of any other are fitted (its fill data is in polyline parameters, moved onto them).
    const bool asRead = f.hasSourceChains();
    const bool withFills = !f.fills.empty() && (asRead || f.vertexW.empty());  // as below
    std::vector<ThickQuadraticChain> chains(static_cast<size_t>(g.strokeCount()));
    auto strokeTag = [&](int i) {
        return chain(g.stroke(i), asRead ? &f.vertexW[i] : nullptr, asRead ? f.quadratics[i] : 0, !withFills, chains[i]);
    };
    // Labels become stroke groups: consecutive strokes of one label form a group.
    for (int i = 0; i < g.strokeCount();) {
        const Stroke& s = g.stroke(i);
        if (s.label.empty()) {
            colorTag(s, objects);
            objects.push_back(strokeTag(i));
            ++i;
            continue;
        }
        std::vector<size_t> members;
        int j = i;
        while (j < g.strokeCount() && g.stroke(j).label == s.label) {
            colorTag(g.stroke(j), members);
            members.push_back(strokeTag(j++));
        }
        objects.push_back(group(1, members));
        i = j;
    }
    // A read frame whose strokes changed in place (not through replaceDrawing) has fill data for
    // strokes it no longer has: none is written.
    std::vector<PliFillBranch> fills;
    if (asRead) fills = f.fills;
    else if (f.vertexW.empty()) fills = onChains(f.fills, g, chains);
    if (!fills.empty()) objects.push_back(fillTag(f, fills, !asRead));
    unsigned long maxOffset = 0;
    for (size_t o : objects) maxOffset = std::max<unsigned long>(maxOffset, o);
    setWidth(std::max(width_, widthForUnsigned(maxOffset)));
    std::string image = frameHeader(f);
    for (size_t o : objects) udyn(image, o, width_);
    tag(16, image);  // IMAGE
}

std::string writePli(const PliLevel& level, const PliReadOptions& options)
{
    if (level.frames.empty()) throw Error("pli: a level needs at least one frame");
    for (const PliFrame& f : level.frames)
        if (f.number < 1 || f.number > 65535) throw Error("pli: frame number " + std::to_string(f.number) + " is out of range (1 … 65535)");
    return PliWriter(options).write(level);
}

}  // namespace toonalgo
