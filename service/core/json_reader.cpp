#include "json_reader.h"

#include <cmath>
#include <limits>

namespace indicial::service {

namespace {

// Deeper documents are refused while parsing: the parser itself is iterative, but copying,
// comparing, dumping, validating and canonicalising a document recurse once per level.
constexpr std::size_t kMaxNesting = 128;

// A key as one token of a JSON pointer (RFC 6901: ~ -> ~0, / -> ~1).
std::string pointer_token(const std::string& key) {
  std::string escaped;
  for (char c : key) escaped += (c == '~') ? "~0" : (c == '/') ? "~1" : std::string(1, c);
  return escaped;
}

// Tracks where the parser is, so that an error inside a value (an overflowing number, invalid
// UTF-8 in a string) can name the field as a JSON pointer.
class ParsePosition {
 public:
  bool on_event(nlohmann::json::parse_event_t event, const nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
        enter(false);
        break;
      case Event::array_start:
        enter(true);
        break;
      case Event::key:
        frames_.back().key = parsed.get<std::string>();
        break;
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        [[fallthrough]];
      case Event::value:
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
        break;
    }
    return true;
  }

  std::string pointer() const {
    std::string pointer;
    for (const Frame& frame : frames_) {
      pointer += "/" + (frame.array ? std::to_string(frame.index) : pointer_token(frame.key));
    }
    return pointer;
  }

 private:
  struct Frame {
    bool array;
    std::string key;
    int index;
  };
  void enter(bool array) {
    if (frames_.size() == kMaxNesting) {
      throw RequestError(400, "Malformed JSON",
                         {{"", "nesting deeper than " + std::to_string(kMaxNesting) + " levels"}});
    }
    frames_.push_back({array, "", 0});
  }
  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json parse_request_body(const std::string& body) {
  if (body.empty()) throw RequestError(400, "Malformed JSON", {{"", "the request body is empty"}});
  ParsePosition position;
  try {
    return nlohmann::json::parse(
        body, [&position](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
          return position.on_event(event, parsed);
        });
  } catch (const nlohmann::json::out_of_range&) {
    throw RequestError(position.pointer(), "is a number outside the range of a double");
  } catch (const nlohmann::json::parse_error& error) {
    throw RequestError(400, "Malformed JSON",
                       {{position.pointer(),
                         "not valid JSON (or not UTF-8) near byte " + std::to_string(error.byte)}});
  }
}

void require(bool condition, const std::string& pointer, const std::string& message) {
  if (!condition) throw RequestError(pointer, message);
}

double finite_number(const nlohmann::json& value, const std::string& pointer) {
  require(value.is_number(), pointer, "must be a number");
  const double number = value.get<double>();
  require(std::isfinite(number), pointer, "must be a finite number");
  return number;
}

ObjectReader::ObjectReader(const nlohmann::json& value, std::string pointer)
    : value_(value), pointer_(std::move(pointer)) {
  require(value_.is_object(), pointer_, "must be an object");
}

bool ObjectReader::has(const char* key) const { return value_.contains(key); }

const nlohmann::json& ObjectReader::at(const char* key) const {
  require(has(key), pointer_to(key), "is required");
  return value_.at(key);
}

double ObjectReader::number(const char* key) const {
  return finite_number(at(key), pointer_to(key));
}

double ObjectReader::number_or(const char* key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

int ObjectReader::integer(const char* key, int minimum, int maximum) const {
  const nlohmann::json& value = at(key);
  const std::string pointer = pointer_to(key);
  const double number = finite_number(value, pointer);
  require(std::floor(number) == number, pointer, "must be an integer");
  require(number >= minimum && number <= maximum, pointer,
          "must be between " + std::to_string(minimum) + " and " + std::to_string(maximum));
  return static_cast<int>(number);
}

int ObjectReader::integer_or(const char* key, int fallback, int minimum, int maximum) const {
  return has(key) ? integer(key, minimum, maximum) : fallback;
}

bool ObjectReader::boolean_or(const char* key, bool fallback) const {
  if (!has(key)) return fallback;
  require(value_.at(key).is_boolean(), pointer_to(key), "must be true or false");
  return value_.at(key).get<bool>();
}

std::string ObjectReader::string(const char* key) const {
  const nlohmann::json& value = at(key);
  require(value.is_string(), pointer_to(key), "must be a string");
  return value.get<std::string>();
}

std::vector<double> ObjectReader::numbers(const char* key) const {
  const nlohmann::json& value = at(key);
  const std::string pointer = pointer_to(key);
  require(value.is_array(), pointer, "must be an array of numbers");
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    numbers.push_back(finite_number(value[i], pointer + "/" + std::to_string(i)));
  }
  return numbers;
}

ObjectReader ObjectReader::object(const char* key) const {
  return ObjectReader(at(key), pointer_to(key));
}

}  // namespace indicial::service
