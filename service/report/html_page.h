// The frame of every HTML page of the service: one inline stylesheet, no script and no external
// asset, served under a Content-Security-Policy that allows that stylesheet (by its hash), data:
// images and nothing else. Pages put every interpolated text through escape_xml (svg_plot.h),
// which is also the HTML escaping of text and quoted attribute values.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "http_types.h"

namespace indicial::service {

// The Content-Security-Policy of the pages.
const std::string& html_content_security_policy();

// A complete HTML5 document: `title` (text, escaped here) and `body` (HTML, as given); a
// browser reloads it every `refresh_s` seconds when positive (no script needed).
std::string html_document(std::string_view title, std::string_view body, int refresh_s = 0);

// 200 text/html; charset=utf-8 with the policy, X-Content-Type-Options: nosniff, no caching and
// no referrer.
HttpResponse html_response(std::string document);

// <a href="href">text</a>, both escaped.
std::string html_link(std::string_view href, std::string_view text);

// A JSON value as the text of a table cell: numbers to four significant digits, null as a
// dash, booleans as yes/no, strings as they are; escaped.
std::string html_cell(const nlohmann::json& value);

// A warning of a document as a list item: its message, else the whole warning.
std::string html_warning(const nlohmann::json& warning);

// A table of `header` cells (no header row when empty) and `rows` of cells; the cells are HTML
// as given, each wrapped in <td> unless it is a <td> element already.
std::string html_table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows);

// A number as "%.4g" writes it (four significant digits).
std::string short_number(double value);

// A complex number {"re", "im"} as "re + im j", four significant digits each.
std::string html_complex(const nlohmann::json& value);

// <section> with an <h2> `heading` (text, escaped) over `content` (HTML, as given).
std::string html_section(std::string_view heading, std::string_view content);

// A section of one figure: `svg` inline.
std::string html_figure_section(std::string_view heading, std::string_view svg);

// The section listing `warnings` (an array of a document's warnings); empty when there are none.
std::string html_warnings_section(const nlohmann::json& warnings);

// The section showing the request a page answers, as indented JSON.
std::string html_request_section(const nlohmann::json& request);

}  // namespace indicial::service
