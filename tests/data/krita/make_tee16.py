import os, sys
from krita import Krita
def main(args):
    log = open("/tmp/kr/log16.txt", "w"); sys.stdout = log; sys.stderr = log
    status = 1
    try:
        out = args[0]
        k = Krita.instance()
        w, h = 200, 160
        doc = k.createDocument(w, h, "tee16", "RGBA", "U16", "", 300.0)
        root = doc.rootNode()
        ink = doc.createNode("Ink", "paintlayer")
        root.addChildNode(ink, None)
        # 16-bit BGRA, little-endian: white paper, a black T, and one mid-grey square (0x8080) whose
        # 8-bit value must come out as 128.
        white, black, grey = b"\xff\xff" * 4, b"\x00\x00" * 3 + b"\xff\xff", b"\x80\x80" * 3 + b"\xff\xff"
        px = bytearray(white * (w * h))
        for y in range(h):
            for x in range(w):
                i = 8 * (y * w + x)
                if (abs(y - 30) < 3 and 20 <= x < 180) or (abs(x - 100) < 3 and 30 <= y < 130):
                    px[i:i+8] = black
                elif 150 <= x < 160 and 100 <= y < 110:
                    px[i:i+8] = grey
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
