// core/codecs_module.h (private) — finds and loads the OpenCV image-codecs module on first use.
//
// Looked for, in order: $TOONALGO_CODECS_MODULE (a path); beside the binary or module that holds the
// core (the `toonalgo` command, a test, the Python module inside Krita); <that dir>/../lib/toonalgo/;
// the install's library folder; the bare name through the loader's search path.
// Out: the read function, or nullptr with `why` saying which paths were tried and what dlopen said.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace toonalgo {

using CodecsRead = int (*)(const char* path, int flags, cv::Mat* out, char* error, int errorSize);

CodecsRead opencvCodecsRead(std::string& why);

}  // namespace toonalgo
