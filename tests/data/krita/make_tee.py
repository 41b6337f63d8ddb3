import os, sys
from krita import Krita
def main(args):
    # args: OUT.kra [U16]. U8 makes tee.kra; U16 makes tee16.kra, which also has a grey square of
    # 0x8080 whose 8-bit value must read as 128.
    depth = args[1] if len(args) > 1 else "U8"
    log = open("/tmp/kr/log%s.txt" % depth, "w"); sys.stdout = log; sys.stderr = log
    status = 1
    try:
        out = args[0]
        k = Krita.instance()
        w, h = 200, 160
        name = "tee" if depth == "U8" else "tee16"
        doc = k.createDocument(w, h, name, "RGBA", depth, "", 300.0)
        root = doc.rootNode()
        ink = doc.createNode("Ink", "paintlayer")
        root.addChildNode(ink, None)
        if depth == "U8":
            vec = doc.createVectorLayer("Sketch")
            root.addChildNode(vec, None)
        c = 1 if depth == "U8" else 2  # bytes per channel, little-endian
        white, black, grey = b"\xff" * (4 * c), b"\x00" * (3 * c) + b"\xff" * c, b"\x80" * (3 * c) + b"\xff" * c
        px = bytearray(white * (w * h))
        for y in range(h):
            for x in range(w):
                i = 4 * c * (y * w + x)
                if (abs(y - 30) < 3 and 20 <= x < 180) or (abs(x - 100) < 3 and 30 <= y < 130):
                    px[i:i + 4 * c] = black
                elif depth == "U16" and 150 <= x < 160 and 100 <= y < 110:
                    px[i:i + 4 * c] = grey
        ink.setPixelData(bytes(px), 0, 0, w, h)
        doc.waitForDone()
        doc.setBatchmode(True)
        ok = doc.saveAs(out)
        doc.waitForDone()
        print("saved", ok, [n.name() + ":" + n.type() + ":" + n.colorDepth() for n in root.childNodes()], flush=True)
        status = 0 if ok else 2
    except Exception:
        import traceback; traceback.print_exc()
    sys.stdout.flush()
    os._exit(status)
