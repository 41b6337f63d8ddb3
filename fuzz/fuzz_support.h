// fuzz/fuzz_support.h — what every libFuzzer target shares.
//
// A reader may refuse its input only with toonalgo::Error (the one-line message users see); any other
// exception escapes LLVMFuzzerTestOneInput and libFuzzer reports it as a crash, as it does for ASan
// and UBSan findings. Limits are the defaults users get (toonalgo/core/limits.h).
#pragma once
#include "toonalgo/core/error.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace toonalgo::fuzz {

inline std::string_view asText(const uint8_t* data, size_t size) { return {reinterpret_cast<const char*>(data), size}; }

// Runs `f`; a refusal by Error is an accepted outcome.
template <class F>
int refusedOrRead(F&& f)
{
    try {
        f();
    } catch (const toonalgo::Error&) {
    }
    return 0;
}

}  // namespace toonalgo::fuzz
