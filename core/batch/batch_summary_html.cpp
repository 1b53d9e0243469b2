// summary.html: one page a person reads a batch in, rooms needing a look
// first (failed, then with warnings), each with its plan's thumbnail. Plain
// HTML and CSS, no script: opens from the disk in any browser.
#include <cstdio>

#include "batch_tasks.h"

namespace holo {
namespace {

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string number(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string row(const nlohmann::json& t) {
  const std::string status = t.value("status", "failed");
  std::string notes;
  if (t.contains("error")) notes += "<div class=err>" + escaped(t.value("error", "")) + "</div>";
  size_t shown = 0;
  for (const auto& w : t.value("warnings", nlohmann::json::array()))
    if (shown++ < 3)
      notes += "<div>" + escaped(w.is_string() ? w.get<std::string>() : w.dump()) + "</div>";
  if (shown > 3) notes += "<div>... " + std::to_string(shown - 3) + " more in report.json</div>";
  const std::string plan = t.value("plan", "");
  const std::string name = escaped(t.value("name", ""));
  return "<tr class=" + status + "><td>" +
         (plan.empty() ? std::string("<div class=noplan>no plan</div>")
                       : "<a href=\"" + escaped(plan) + "\"><img src=\"" + escaped(plan) +
                             "\" alt=\"plan of " + name + "\"></a>") +
         "</td><td><b>" + name + "</b><div class=path>" + escaped(t.value("scan", "")) +
         "</div></td><td class=" + status + ">" + status + "</td><td class=n>" +
         (t.contains("area_m2") ? number(t["area_m2"].get<double>(), "%.2f m&sup2;") : "") +
         "</td><td>" + (t.contains("walls") ? std::to_string(t["walls"].get<size_t>()) : "") +
         "</td><td>" + (t.contains("openings") ? std::to_string(t["openings"].get<size_t>()) : "") +
         "</td><td>" + number(t.value("seconds", 0.0), "%.1f s") + "</td><td>" + notes +
         "</td></tr>\n";
}

}  // namespace

std::string batch_summary_html(const nlohmann::json& summary) {
  const auto& c = summary["counts"];
  std::string html =
      "<!doctype html>\n<html><head><meta charset=utf-8><title>holorecon batch</title><style>\n"
      "body{font-family:sans-serif;margin:1.5em;color:#222}table{border-collapse:collapse}\n"
      "td,th{border-bottom:1px solid #ddd;padding:6px 10px;text-align:left;vertical-align:top}\n"
      "img{width:160px;height:113px;object-fit:contain;background:#fff;border:1px solid #ccc}\n"
      ".noplan{width:160px;height:113px;background:#eee;color:#888;text-align:center;"
      "line-height:113px}\n"
      "td.failed{color:#b00;font-weight:bold}td.warnings{color:#a60}td.ok{color:#070}\n"
      ".path{color:#777;font-size:85%}.err{color:#b00}td.n{white-space:nowrap}\n</style></"
      "head><body>\n"
      "<h1>holorecon batch</h1>\n<p>" +
      std::to_string(summary["tasks"].size()) +
      " scans: " + std::to_string(c["failed"].get<int>()) + " failed, " +
      std::to_string(c["warnings"].get<int>()) + " with warnings, " +
      std::to_string(c["ok"].get<int>()) + " ok; " +
      number(summary.value("run_seconds", 0.0), "%.1f") +
      " s of runs. Rooms needing a look first.</p>\n<table>\n<tr><th>plan</th><th>scan</th>"
      "<th>status</th><th>floor</th><th>walls</th><th>openings</th><th>time</th><th>notes</th>"
      "</tr>\n";
  for (const auto& t : summary["tasks"]) html += row(t);
  return html + "</table>\n</body></html>\n";
}

}  // namespace holo
