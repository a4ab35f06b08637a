// A static HTML page, written as plain text (the case report's index.html):
// headings, paragraphs, tables, figures with captions; every text escaped.
// No script and no outside resource, so it opens from a file anywhere.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tunica::report {

/// `text` with &, <, >, " as entities.
std::string escape_html(const std::string& text);

class HtmlPage {
 public:
  explicit HtmlPage(const std::string& title);
  /// A heading with an anchor made of its words ("Lumen and wall" ->
  /// #lumen-and-wall); those of level 2 are listed at the page's top.
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);
  /// A table: a header row, then rows of cells (each escaped).
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  void list(const std::vector<std::string>& items);
  /// An image beside the page (`file`: relative to it) with a caption.
  void figure(const std::string& file, const std::string& caption);
  /// Figures side by side, each `file` with its caption.
  void figures(const std::vector<std::pair<std::string, std::string>>& files);
  /// The whole page.
  std::string text() const;

 private:
  std::string title_, body_;
  std::vector<std::pair<std::string, std::string>> contents_;  // anchor, heading
};

}  // namespace tunica::report
