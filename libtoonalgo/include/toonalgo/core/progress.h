// toonalgo/core/progress.h — progress reporting and cancellation for long work.
//
// A toolset calls report(fraction, stage) now and then; the callback returns false to cancel, after
// which the toolset throws toonalgo::Cancelled. Front ends draw a bar (CLI), a Krita progress dialog, …
#pragma once

#include "toonalgo/core/error.h"

#include <functional>
#include <string_view>

namespace toonalgo {

// fraction in [0, 1] of the current stage; return false to request cancellation.
using ProgressFn = std::function<bool(double fraction, std::string_view stage)>;

class Cancelled : public Error {
public:
    Cancelled() : Error("cancelled by the user") {}
};

// Calls fn when set; throws Cancelled when it asks to stop.
inline void reportProgress(const ProgressFn& fn, double fraction, std::string_view stage)
{
    if (fn && !fn(fraction, stage)) throw Cancelled();
}

}  // namespace toonalgo
