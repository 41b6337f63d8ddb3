#include "demo_report.h"

#include "toonalgo/core/atomic_file.h"

namespace toonalgo::cli {

std::string htmlEscape(const std::string& s)
{
    std::string out;
    for (char c : s) {
        switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

void DemoReport::closeFigures()
{
    if (inFigures_) body_ += "</div>\n";
    inFigures_ = false;
}

void DemoReport::section(const std::string& title, const std::string& text)
{
    closeFigures();
    body_ += "<h2>" + htmlEscape(title) + "</h2>\n<p>" + htmlEscape(text) + "</p>\n";
}

void DemoReport::figure(const std::string& image, const std::string& caption, const std::vector<std::string>& links)
{
    if (!inFigures_) body_ += "<div class=\"figs\">\n";
    inFigures_ = true;
    body_ += "<figure><a href=\"" + htmlEscape(image) + "\"><img src=\"" + htmlEscape(image) + "\" alt=\"" +
             htmlEscape(caption) + "\"></a><figcaption>" + htmlEscape(caption);
    for (const std::string& l : links) body_ += " · <a href=\"" + htmlEscape(l) + "\">" + htmlEscape(l) + "</a>";
    body_ += "</figcaption></figure>\n";
}

void DemoReport::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows)
{
    closeFigures();
    body_ += "<table><tr>";
    for (const std::string& h : header) body_ += "<th>" + htmlEscape(h) + "</th>";
    body_ += "</tr>\n";
    for (const auto& row : rows) {
        body_ += "<tr>";
        for (const std::string& c : row) body_ += "<td>" + htmlEscape(c) + "</td>";
        body_ += "</tr>\n";
    }
    body_ += "</table>\n";
}

void DemoReport::write(const std::string& path) const
{
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>ToonAlgo demo</title>\n"
        "<style>body{font-family:sans-serif;margin:2em;max-width:1400px}figure{display:inline-block;margin:.5em;"
        "vertical-align:top}img{max-width:420px;border:1px solid #ccc;background:#fff}figcaption{font-size:.85em;"
        "max-width:420px}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.2em .6em;"
        "text-align:right}</style></head><body>\n<h1>ToonAlgo demo</h1>\n";
    html += body_;
    if (inFigures_) html += "</div>\n";
    html += "</body></html>\n";
    writeFileAtomically(path, html);
}

}  // namespace toonalgo::cli
