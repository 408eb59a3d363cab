// The parts every request shares: the cascade geometry and the set of interblade phase angles.
#pragma once

#include <complex>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "indicial/cascade.h"
#include "json_reader.h"
#include "service_limits.h"

namespace indicial::service {

struct RotorSelection {
  std::optional<int> blades;      // B when the request named a rotor
  std::vector<double> ibpas_deg;  // as given, or 360 l / B
  std::vector<double> ibpas;      // [rad]
};

// The cascade of a request: the engine's geometry and the stagger as the request wrote it.
struct CascadeInput {
  Cascade geometry;
  double stagger_deg = 0.0;
};

// request["cascade"]: stagger_deg in (-90, 90), pitch_chord_ratio > 0, elastic_axis,
// mach in [0, 1) (default 0).
CascadeInput read_cascade(const ObjectReader& request);

// request["blades"] or request["ibpa_deg"] (exactly one; blades only when ibpa_deg is not allowed).
RotorSelection read_rotor(const ObjectReader& request, const Limits& limits, bool allow_ibpa_list);

// The cascade as the API writes it (degrees, SI).
nlohmann::json cascade_json(const CascadeInput& cascade);

// The sign and normalisation conventions every coefficient document states.
nlohmann::json conventions_json();

nlohmann::json complex_json(std::complex<double> value);

double degrees(double radians);
double radians(double degrees);

}  // namespace indicial::service
