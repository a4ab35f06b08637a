#include "report/html.hpp"

#include "core/markup.hpp"

#include <cctype>

namespace tunica::report {

std::string escape_html(const std::string& text) { return escape_markup(text); }

HtmlPage::HtmlPage(const std::string& title) : title_(title) {}

void HtmlPage::heading(const std::string& text, int level) {
  const std::string h = "h" + std::to_string(level);
  std::string id;  // the anchor: lower case, words joined by '-'
  for (char c : text)
    if (std::isalnum(static_cast<unsigned char>(c)))
      id += char(std::tolower(static_cast<unsigned char>(c)));
    else if (!id.empty() && id.back() != '-')
      id += '-';
  while (!id.empty() && id.back() == '-') id.pop_back();
  if (level == 2) contents_.push_back({id, text});
  body_ += "<" + h + " id=\"" + id + "\">" + escape_html(text) + "</" + h + ">\n";
}

void HtmlPage::paragraph(const std::string& text) { body_ += "<p>" + escape_html(text) + "</p>\n"; }

void HtmlPage::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  body_ += "<table>\n<tr>";
  for (const auto& h : header) body_ += "<th>" + escape_html(h) + "</th>";
  body_ += "</tr>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    for (const auto& cell : row) body_ += "<td>" + escape_html(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlPage::list(const std::vector<std::string>& items) {
  body_ += "<ul>\n";
  for (const auto& item : items) body_ += "<li>" + escape_html(item) + "</li>\n";
  body_ += "</ul>\n";
}

void HtmlPage::figure(const std::string& file, const std::string& caption) { figures({{file, caption}}); }

void HtmlPage::figures(const std::vector<std::pair<std::string, std::string>>& files) {
  body_ += "<div class=\"row\">\n";
  for (const auto& [file, caption] : files)
    body_ += "<figure><img src=\"" + escape_html(file) + "\" alt=\"" + escape_html(caption) + "\"><figcaption>" +
             escape_html(caption) + "</figcaption></figure>\n";
  body_ += "</div>\n";
}

std::string HtmlPage::text() const {
  std::string nav = "<nav>";
  for (size_t k = 0; k < contents_.size(); ++k)
    nav += std::string(k ? " | " : "") + "<a href=\"#" + contents_[k].first + "\">" + escape_html(contents_[k].second) +
           "</a>";
  nav += "</nav>\n";
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape_html(title_) +
         "</title>\n<style>\n"
         "body { font-family: sans-serif; max-width: 1700px; margin: 1em auto; padding: 0 1em; color: #222; }\n"
         "h2 { border-bottom: 1px solid #ccc; margin-top: 1.6em; }\n"
         "table { border-collapse: collapse; margin: 0.5em 0; }\n"
         "th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }\n"
         "th { background: #f2f2f2; }\n"
         ".row { display: flex; flex-wrap: wrap; gap: 1em; }\n"
         "figure { margin: 0.5em 0; }\n"
         "figure img { max-width: 660px; width: 100%; border: 1px solid #ddd; }\n"
         "figcaption { font-size: 0.9em; color: #555; max-width: 660px; }\n"
         "</style>\n</head>\n<body>\n<h1>" +
         escape_html(title_) + "</h1>\n" + nav + body_ + "</body>\n</html>\n";
}

}  // namespace tunica::report
