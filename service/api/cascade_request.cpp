#include "cascade_request.h"

#include <cmath>

namespace indicial::service {

double degrees(double radians) { return radians * 180.0 / kPi; }
double radians(double degrees) { return degrees * kPi / 180.0; }

CascadeInput read_cascade(const ObjectReader& request) {
  const ObjectReader cascade = request.object("cascade");
  const double stagger_deg = cascade.number("stagger_deg");
  require(std::abs(stagger_deg) < 90.0, cascade.pointer_to("stagger_deg"),
          "must lie strictly between -90 and 90 degrees");
  const double pitch = cascade.number("pitch_chord_ratio");
  require(pitch > 0.0, cascade.pointer_to("pitch_chord_ratio"), "must be > 0");
  require(pitch <= 1000.0, cascade.pointer_to("pitch_chord_ratio"), "must be <= 1000");
  const double elastic_axis = cascade.number_or("elastic_axis", 0.5);
  require(std::abs(elastic_axis - 0.5) <= 10.0, cascade.pointer_to("elastic_axis"),
          "must lie within 10 chords of mid-chord");
  const double mach = cascade.number_or("mach", 0.0);
  require(mach >= 0.0 && mach < 1.0, cascade.pointer_to("mach"),
          "must satisfy 0 <= mach < 1 (subsonic flow)");
  return {Cascade{radians(stagger_deg), pitch, elastic_axis, mach}, stagger_deg};
}

RotorSelection read_rotor(const ObjectReader& request, const Limits& limits, bool allow_ibpa_list) {
  RotorSelection rotor;
  const bool has_list = allow_ibpa_list && request.has("ibpa_deg");
  if (request.has("blades") && has_list) {
    throw RequestError(request.pointer_to("ibpa_deg"), "give either blades or ibpa_deg, not both");
  }
  if (has_list) {
    rotor.ibpas_deg = request.numbers("ibpa_deg");
    require(!rotor.ibpas_deg.empty(), request.pointer_to("ibpa_deg"), "must not be empty");
    require(static_cast<int>(rotor.ibpas_deg.size()) <= limits.max_blades,
            request.pointer_to("ibpa_deg"),
            "must list at most " + std::to_string(limits.max_blades) + " phase angles");
  } else {
    const int blades = request.integer("blades", 1, limits.max_blades);
    rotor.blades = blades;
    for (int l = 0; l < blades; ++l) rotor.ibpas_deg.push_back(360.0 * l / blades);
  }
  for (double angle : rotor.ibpas_deg) rotor.ibpas.push_back(wrap_ibpa(radians(angle)));
  if (rotor.blades) rotor.ibpas = rotor_ibpas(*rotor.blades);
  return rotor;
}

nlohmann::json cascade_json(const CascadeInput& cascade) {
  return {{"stagger_deg", cascade.stagger_deg},
          {"pitch_chord_ratio", cascade.geometry.pitch_chord_ratio},
          {"elastic_axis", cascade.geometry.elastic_axis},
          {"mach", cascade.geometry.mach}};
}

nlohmann::json conventions_json() {
  return {
      {"time_dependence", "exp(j k s), s = t U / c"},
      {"reduced_frequency", "k = omega c / U on the full chord"},
      {"bending", "h along +y (up), normal to the chord"},
      {"pitch", "alpha nose down positive about the elastic axis x_ea"},
      {"lift", "L along +y"},
      {"moment", "M about the elastic axis, nose down positive"},
      {"normalisation",
       "L = rho U c C_Lh hdot + rho U^2 c C_La alpha; M = rho U c^2 C_Mh hdot + rho U^2 c^2 C_Ma "
       "alpha"},
      {"blade_offset", "blade m+1 sits at s (sin xi, cos xi) from blade m in chord axes"},
      {"interblade_phase",
       "blade m moves as X exp(j (k s + m beta)); beta > 0 means blade m+1 leads"},
  };
}

nlohmann::json complex_json(std::complex<double> value) {
  return {{"re", value.real()}, {"im", value.imag()}};
}

}  // namespace indicial::service
