// A sweep of one positive quantity in a request: evenly spaced or listed.
#pragma once

#include <string>
#include <vector>

#include "json_reader.h"

namespace indicial::service {

// request[key]: {"from", "to", "points"} (evenly spaced, both ends included, 2..max_points) or a
// strictly ascending list of 1..max_points values, every value > 0. `values` names them in
// messages ("velocities"), `unit` is their unit ("m/s").
std::vector<double> read_sweep(const ObjectReader& request, const char* key, const char* values,
                               const char* unit, int max_points);

}  // namespace indicial::service
