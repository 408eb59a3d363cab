#include "sweep_request.h"

namespace indicial::service {

std::vector<double> read_sweep(const ObjectReader& request, const char* key, const char* values,
                               const char* unit, int max_points) {
  const std::string pointer = request.pointer_to(key);
  if (request.has(key) && request.at(key).is_array()) {
    const std::vector<double> list = request.numbers(key);
    require(!list.empty() && static_cast<int>(list.size()) <= max_points, pointer,
            "must list 1.." + std::to_string(max_points) + " " + values);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string item = pointer + "/" + std::to_string(i);
      require(list[i] > 0.0, item, "must be > 0");
      require(i == 0 || list[i] > list[i - 1], item,
              "must exceed the value before it (the list is strictly ascending)");
    }
    return list;
  }
  const ObjectReader range = request.object(key);
  const double from = range.number("from");
  require(from > 0.0, range.pointer_to("from"), "must be > 0");
  const double to = range.number("to");
  require(to > from, range.pointer_to("to"),
          "must exceed " + std::string(key) + "/from (" + std::to_string(from) + " " + unit + ")");
  const int points = range.integer("points", 2, max_points);
  std::vector<double> sweep(points);
  for (int i = 0; i < points; ++i) sweep[i] = from + (to - from) * i / (points - 1);
  sweep.back() = to;
  return sweep;
}

}  // namespace indicial::service
