// Text inside XML or HTML (SimVascular's .pth/.ctgr, the case report's page).
#pragma once
#include <string>

namespace tunica {

/// `text` with &, <, >, " as entities: safe as element text and as a
/// double-quoted attribute value.
std::string escape_markup(const std::string& text);

}  // namespace tunica
