// Krita .kra documents (krita_plugin): the ZIP, maindoc.xml, every layer's content (vector layers'
// SVG, paint layers' tiles and keyframes), and the document written back.
#include "fuzz_support.h"
#include "toonalgo/krita/kra.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    using namespace toonalgo;
    return fuzz::refusedOrRead([&] {
        const KraDocument doc = KraDocument::fromBytes(std::string(fuzz::asText(data, size)), "fuzz.kra");
        for (const KraLayer& l : doc.layers()) {
            try {
                if (l.nodeType == "shapelayer") (void)doc.vectorLayer(l.path);
                else if (l.nodeType == "paintlayer") (void)doc.paintLayerFrames(l.path);
            } catch (const Error&) {  // one bad layer does not hide the others
            }
        }
        (void)KraDocument::fromBytes(doc.toBytes(), "rewritten.kra");
    });
}
