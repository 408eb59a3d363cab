// An SVG picture parsed by a real XML parser (expat) into a tree of elements, for tests that
// look at what a picture draws and where: elements by name and class, their attributes as
// numbers, and the extent of their text.
#pragma once

#include <expat.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace indicial::service::testing {

struct SvgElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // the character data directly inside
  std::vector<std::unique_ptr<SvgElement>> children;

  bool has(const std::string& attribute) const { return attributes.count(attribute) > 0; }
  std::string attribute(const std::string& name_of) const {
    const auto at = attributes.find(name_of);
    return at == attributes.end() ? "" : at->second;
  }
  double number(const std::string& name_of) const { return std::stod(attributes.at(name_of)); }

  // Every element below this one (not itself) named `element_name` ("" for every one), in
  // document order.
  std::vector<const SvgElement*> all(const std::string& element_name = "") const {
    std::vector<const SvgElement*> found;
    collect(element_name, found);
    return found;
  }

 private:
  void collect(const std::string& element_name, std::vector<const SvgElement*>& found) const {
    for (const auto& child : children) {
      if (element_name.empty() || child->name == element_name) found.push_back(child.get());
      child->collect(element_name, found);
    }
  }
};

// The root <svg> element of `text`; throws std::runtime_error naming the line of the first
// error when the text is not well-formed XML.
inline std::unique_ptr<SvgElement> parse_svg(const std::string& text) {
  struct Builder {
    std::unique_ptr<SvgElement> root;
    std::vector<SvgElement*> open;
  } builder;
  const std::unique_ptr<XML_ParserStruct, decltype(&XML_ParserFree)> parser(
      XML_ParserCreate("UTF-8"), &XML_ParserFree);
  XML_SetUserData(parser.get(), &builder);
  XML_SetElementHandler(
      parser.get(),
      [](void* data, const XML_Char* name, const XML_Char** attributes) {
        auto& b = *static_cast<Builder*>(data);
        auto element = std::make_unique<SvgElement>();
        element->name = name;
        for (int i = 0; attributes[i] != nullptr; i += 2) {
          element->attributes[attributes[i]] = attributes[i + 1];
        }
        SvgElement* raw = element.get();
        if (b.open.empty()) {
          b.root = std::move(element);
        } else {
          b.open.back()->children.push_back(std::move(element));
        }
        b.open.push_back(raw);
      },
      [](void* data, const XML_Char*) { static_cast<Builder*>(data)->open.pop_back(); });
  XML_SetCharacterDataHandler(parser.get(), [](void* data, const XML_Char* s, int length) {
    auto& b = *static_cast<Builder*>(data);
    if (!b.open.empty()) b.open.back()->text.append(s, static_cast<std::size_t>(length));
  });
  if (XML_Parse(parser.get(), text.data(), static_cast<int>(text.size()), 1) != XML_STATUS_OK) {
    throw std::runtime_error(std::string("not well-formed XML at line ") +
                             std::to_string(XML_GetCurrentLineNumber(parser.get())) + ": " +
                             XML_ErrorString(XML_GetErrorCode(parser.get())));
  }
  if (!builder.root || builder.root->name != "svg") throw std::runtime_error("no <svg> root");
  return std::move(builder.root);
}

// The horizontal extent [left, right] of a <text> element's text at its font-size (12 px unless
// it says), counting 0.6 em a character (a UTF-8 character once), a typical sans-serif width.
inline std::pair<double, double> text_extent(const SvgElement& text) {
  const double font_size = text.has("font-size") ? text.number("font-size") : 12.0;
  double characters = 0;
  for (unsigned char c : text.text) characters += (c & 0xC0) == 0x80 ? 0 : 1;
  const double width = 0.6 * font_size * characters;
  const double x = text.number("x");
  const std::string anchor = text.attribute("text-anchor");
  if (anchor == "end") return {x - width, x};
  if (anchor == "middle") return {x - width / 2, x + width / 2};
  return {x, x + width};
}

// A linear axis as the picture draws it, read from its outermost tick labels: value -> px.
struct DrawnAxis {
  double value0 = 0, pixel0 = 0, value1 = 1, pixel1 = 1;
  double pixel(double value) const {
    return pixel0 + (value - value0) / (value1 - value0) * (pixel1 - pixel0);
  }
};

// A panel of an SvgPlot picture as drawn: its frame (the plot area) and its two axes.
struct DrawnPanel {
  const SvgElement* group = nullptr;
  double left = 0, top = 0, right = 0, bottom = 0;
  DrawnAxis x, y;
};

// The panels of a picture, in order: each top-level group with a frame (an unfilled rect
// stroked #333); its x ticks are the centred labels 16 px below the frame, its y ticks the
// end-anchored labels 6 px left of it.
inline std::vector<DrawnPanel> drawn_panels(const SvgElement& root) {
  std::vector<DrawnPanel> panels;
  for (const auto& child : root.children) {
    if (child->name != "g") continue;
    DrawnPanel panel;
    panel.group = child.get();
    bool framed = false;
    for (const SvgElement* rect : child->all("rect")) {
      if (rect->attribute("fill") != "none" || rect->attribute("stroke") != "#333") continue;
      panel.left = rect->number("x");
      panel.top = rect->number("y");
      panel.right = panel.left + rect->number("width");
      panel.bottom = panel.top + rect->number("height");
      framed = true;
    }
    if (!framed) continue;
    std::vector<std::pair<double, double>> x_ticks, y_ticks;  // (value, px)
    for (const SvgElement* text : child->all("text")) {
      if (!text->has("x") || !text->has("y")) continue;
      const std::string anchor = text->attribute("text-anchor");
      if (anchor == "middle" && std::abs(text->number("y") - (panel.bottom + 16)) < 0.06) {
        x_ticks.emplace_back(std::stod(text->text), text->number("x"));
      } else if (anchor == "end" && std::abs(text->number("x") - (panel.left - 6)) < 0.06) {
        y_ticks.emplace_back(std::stod(text->text), text->number("y") - 4);  // baseline 4 px low
      }
    }
    if (x_ticks.size() < 2 || y_ticks.size() < 2) throw std::runtime_error("a panel lacks ticks");
    panel.x = {x_ticks.front().first, x_ticks.front().second, x_ticks.back().first,
               x_ticks.back().second};
    panel.y = {y_ticks.front().first, y_ticks.front().second, y_ticks.back().first,
               y_ticks.back().second};
    panels.push_back(panel);
  }
  return panels;
}

}  // namespace indicial::service::testing
