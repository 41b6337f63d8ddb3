#include "progress_bar.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace toonalgo::cli {

ProgressBar::ProgressBar() : enabled_(::isatty(STDOUT_FILENO) && ::isatty(STDERR_FILENO)) {}

ProgressBar::~ProgressBar() { finish(); }

ProgressFn ProgressBar::callback()
{
    return [this](double f, std::string_view stage) {
        update(f, stage);
        return true;
    };
}

void ProgressBar::update(double fraction, std::string_view stage)
{
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && fraction < 1.0 && now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    const int width = 30;
    const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * width + 0.5);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(width, '-');
    std::fprintf(stderr, "\r%-24.24s [%s] %3d%%", std::string(stage).c_str(), bar.c_str(),
                 static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100 + 0.5));
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish()
{
    if (enabled_ && drawn_) {
        std::fprintf(stderr, "\r%70s\r", "");
        std::fflush(stderr);
    }
    drawn_ = false;
}

}  // namespace toonalgo::cli
