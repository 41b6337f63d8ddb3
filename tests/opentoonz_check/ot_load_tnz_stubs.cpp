// Stand-ins for the three scanner symbols toonzlib's scanner parameters reach and scene loading never
// calls (tnzbase's TWAIN and USB scanner sources are per platform, not built by the check script):
// each aborts with a message if it is ever called. Defined by their linker names (the constructors of
// TScannerTwain and TUSBScannerIO: no vtables needed). Linked into ot_load_tnz only.
#include <cstdio>
#include <cstdlib>

namespace {
[[noreturn]] void notBuilt(const char* what)
{
    std::fprintf(stderr, "ot_load_tnz: %s is not built (scanner support)\n", what);
    std::abort();
}
}  // namespace

extern "C" {
void scannerTwainCtor(void*) __asm__("_ZN13TScannerTwainC1Ev");
void scannerTwainCtor2(void*) __asm__("_ZN13TScannerTwainC2Ev");
void usbScannerCtor(void*) __asm__("_ZN13TUSBScannerIOC1Ev");
void usbScannerCtor2(void*) __asm__("_ZN13TUSBScannerIOC2Ev");
void scannerTwainCtor(void*) { notBuilt("TScannerTwain"); }
void scannerTwainCtor2(void*) { notBuilt("TScannerTwain"); }
void usbScannerCtor(void*) { notBuilt("TUSBScannerIO"); }
void usbScannerCtor2(void*) { notBuilt("TUSBScannerIO"); }
int TTWAIN_CloseAll(void*) { notBuilt("TTWAIN_CloseAll"); }
}
