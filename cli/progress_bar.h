// cli/progress_bar.h — a one-line progress bar on the terminal; silent when stdout is not a terminal.
#pragma once

#include "toonalgo/core/progress.h"

#include <chrono>
#include <string>

namespace toonalgo::cli {

class ProgressBar {
public:
    ProgressBar();
    ~ProgressBar();
    // The callback to hand to toolsets. Redraws at most ~20 times per second.
    ProgressFn callback();
    void update(double fraction, std::string_view stage);
    void finish();

private:
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace toonalgo::cli
