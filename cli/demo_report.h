// cli/demo_report.h — the HTML page `toonalgo demo` writes: sections of figures and tables.
#pragma once

#include <string>
#include <vector>

namespace toonalgo::cli {

class DemoReport {
public:
    void section(const std::string& title, const std::string& text);
    // A picture (path relative to the report) with a caption and links to related files.
    void figure(const std::string& image, const std::string& caption, const std::vector<std::string>& links = {});
    void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
    // Writes index.html atomically.
    void write(const std::string& path) const;

private:
    std::string body_;
    bool inFigures_ = false;
    void closeFigures();
};

std::string htmlEscape(const std::string& s);

}  // namespace toonalgo::cli
