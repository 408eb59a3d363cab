#include "html_page.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>

#include "digests.h"
#include "svg_plot.h"

namespace indicial::service {
namespace {

constexpr std::string_view kStylesheet =
    "body{font:15px/1.45 system-ui,sans-serif;color:#222;max-width:1300px;margin:0 auto;"
    "padding:0 1.5em 3em}"
    "h1{font-size:1.5em;margin-bottom:.2em}h2{font-size:1.2em;margin-top:1.6em}"
    "header p{margin:.2em 0 1em;color:#555}"
    "nav a{margin-right:1.2em}"
    "table{border-collapse:collapse;margin:.5em 0 1em}"
    "th,td{border:1px solid #ccc;padding:.2em .6em;text-align:right}"
    "th{background:#f3f3f3}th:first-child,td:first-child{text-align:left}"
    "td.fail{background:#fde4e4}"
    ".verdict{display:inline-block;padding:.5em 1em;border-radius:4px;font-weight:bold}"
    ".good{background:#e3f4e3;color:#1b5e20}.bad{background:#fde4e4;color:#8b0000}"
    ".neutral{background:#e8ecf8;color:#223}"
    "figure{margin:1em 0;overflow-x:auto}figure svg{max-width:100%;height:auto}"
    "pre{background:#f7f7f7;border:1px solid #ddd;padding:1em;overflow:auto;max-height:40em}";

// RFC 4648 base 64 of the bytes written as hex digits.
std::string base64_of_hex(const std::string& hex) {
  constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string bytes;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    bytes.push_back(static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16)));
  }
  std::string text;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;  // bytes of this group of three present
    const auto byte = [&](std::size_t j) -> std::uint32_t {
      return j < left ? static_cast<unsigned char>(bytes[i + j]) : 0u;
    };
    const std::uint32_t group = byte(0) << 16 | byte(1) << 8 | byte(2);
    text.push_back(kDigits[(group >> 18) & 63]);
    text.push_back(kDigits[(group >> 12) & 63]);
    text.push_back(left > 1 ? kDigits[(group >> 6) & 63] : '=');
    text.push_back(left > 2 ? kDigits[group & 63] : '=');
  }
  return text;
}

}  // namespace

const std::string& html_content_security_policy() {
  static const std::string policy =
      "default-src 'none'; style-src 'sha256-" +
      base64_of_hex(sha256_hex(std::string(kStylesheet))) +
      "'; img-src data:; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";
  return policy;
}

std::string html_document(std::string_view title, std::string_view body, int refresh_s) {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  if (refresh_s > 0) {
    page += "<meta http-equiv=\"refresh\" content=\"" + std::to_string(refresh_s) + "\">\n";
  }
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<link rel=\"icon\" href=\"data:,\">\n";
  page += "<title>" + escape_xml(title) + "</title>\n";
  page += "<style>" + std::string(kStylesheet) + "</style>\n</head>\n<body>\n";
  page += body;
  page += "</body>\n</html>\n";
  return page;
}

HttpResponse html_response(std::string document) {
  HttpResponse response;
  response.content_type = "text/html; charset=utf-8";
  response.body = std::move(document);
  response.headers.emplace("Content-Security-Policy", html_content_security_policy());
  response.headers.emplace("X-Content-Type-Options", "nosniff");
  response.headers.emplace("Referrer-Policy", "no-referrer");
  response.headers.emplace("Cache-Control", "no-cache");
  return response;
}

std::string html_link(std::string_view href, std::string_view text) {
  return "<a href=\"" + escape_xml(href) + "\">" + escape_xml(text) + "</a>";
}

std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string html_cell(const nlohmann::json& value) {
  if (value.is_null()) return "–";
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number()) return short_number(value.get<double>());
  if (value.is_string()) return escape_xml(value.get<std::string>());
  return escape_xml(value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

std::string html_warning(const nlohmann::json& warning) {
  const bool has_message = warning.is_object() && warning.contains("message");
  return "<li>" + html_cell(has_message ? warning["message"] : warning) + "</li>\n";
}

std::string html_complex(const nlohmann::json& value) {
  const double im = value.value("im", 0.0);
  return short_number(value.value("re", 0.0)) + (im < 0 ? " − " : " + ") +
         short_number(std::abs(im)) + " j";
}

std::string html_section(std::string_view heading, std::string_view content) {
  return "<section>\n<h2>" + escape_xml(heading) + "</h2>\n" + std::string(content) +
         "</section>\n";
}

std::string html_figure_section(std::string_view heading, std::string_view svg) {
  return html_section(heading, "<figure>\n" + std::string(svg) + "</figure>\n");
}

std::string html_warnings_section(const nlohmann::json& warnings) {
  if (!warnings.is_array() || warnings.empty()) return "";
  std::string items;
  for (const nlohmann::json& warning : warnings) items += html_warning(warning);
  return html_section("Warnings", "<ul>\n" + items + "</ul>\n");
}

std::string html_request_section(const nlohmann::json& request) {
  return html_section(
      "Request",
      "<pre>" + escape_xml(request.dump(2, ' ', false, nlohmann::json::error_handler_t::replace)) +
          "</pre>\n");
}

std::string html_table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string table = "<table>\n";
  if (!header.empty()) {
    table += "<tr>";
    for (const std::string& cell : header) table += "<th>" + cell + "</th>";
    table += "</tr>\n";
  }
  for (const auto& row : rows) {
    table += "<tr>";
    for (const std::string& cell : row) {
      table += cell.rfind("<td", 0) == 0 ? cell : "<td>" + cell + "</td>";
    }
    table += "</tr>\n";
  }
  table += "</table>\n";
  return table;
}

}  // namespace indicial::service
