// cli/demo_sections.h — the parts of `toonalgo demo`, one per toolset (demo_<toolset>.cpp).
#pragma once

#include "demo_report.h"

#include <filesystem>

namespace toonalgo::cli {

void demoDenoising(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report);
void demoVectorization(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report);
void demoOpenToonz(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report);
void demoInbetweening(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report);
void demoHybrid(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report);
void demoSegmentation(const std::filesystem::path& samples, const std::filesystem::path& out, DemoReport& report);

}  // namespace toonalgo::cli
