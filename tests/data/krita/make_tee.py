import os, sys
from krita import Krita
def main(args):
    log = open("/tmp/kr/log.txt", "w"); sys.stdout = log; sys.stderr = log
    status = 1
    try:
        out = args[0]
        k = Krita.instance()
        w, h = 200, 160
        doc = k.createDocument(w, h, "tee", "RGBA", "U8", "", 300.0)
        root = doc.rootNode()
        ink = doc.createNode("Ink", "paintlayer")
        root.addChildNode(ink, None)
        vec = doc.createVectorLayer("Sketch")
        root.addChildNode(vec, None)
        px = bytearray(b"\xff\xff\xff\xff" * (w * h))
        for y in range(h):
            for x in range(w):
                if (abs(y - 30) < 3 and 20 <= x < 180) or (abs(x - 100) < 3 and 30 <= y < 130):
                    i = 4 * (y * w + x); px[i:i+4] = b"\x00\x00\x00\xff"
        ink.setPixelData(bytes(px), 0, 0, w, h)
        doc.waitForDone()
        doc.setBatchmode(True)
        ok = doc.saveAs(out)
        doc.waitForDone()
        print("saved", ok, [n.name() + ":" + n.type() for n in root.childNodes()], flush=True)
        status = 0 if ok else 2
    except Exception:
        import traceback; traceback.print_exc()
    sys.stdout.flush()
    os._exit(status)
