#include "forces_request.h"

#include <cstdint>
#include <string>
#include <vector>

#include "indicial/nondimensional_range.h"
#include "input_errors.h"
#include "violations.h"

namespace indicial::service {
namespace {

// motion[key]: one history per blade, all of one length >= 4, each value times `scale`.
std::vector<std::vector<double>> read_histories(const ObjectReader& motion, const char* key,
                                                int blades, double scale) {
  const nlohmann::json& histories = motion.at(key);
  const std::string pointer = motion.pointer_to(key);
  require(histories.is_array() && static_cast<int>(histories.size()) == blades, pointer,
          "must hold one history per blade (" + std::to_string(blades) + ")");
  std::vector<std::vector<double>> values(blades);
  for (int n = 0; n < blades; ++n) {
    const std::string entry = pointer + "/" + std::to_string(n);
    require(histories[n].is_array(), entry, "must be an array of numbers");
    for (std::size_t i = 0; i < histories[n].size(); ++i) {
      values[n].push_back(finite_number(histories[n][i], entry + "/" + std::to_string(i)) * scale);
    }
    require(values[n].size() == values.front().size() && values[n].size() >= 4, entry,
            "every history must have the same number (>= 4) of samples");
  }
  return values;
}

PrescribedMotion read_motion(const ObjectReader& request, int blades, const Limits& limits) {
  const ObjectReader motion = request.object("motion");
  PrescribedMotion prescribed;
  require_all(
      {[&] {
         prescribed.time_step = motion.number("time_step");
         require(prescribed.time_step > 0.0, motion.pointer_to("time_step"), "must be > 0");
       },
       [&] { prescribed.h = read_histories(motion, "h", blades, 1.0); },
       [&] { prescribed.alpha = read_histories(motion, "alpha_deg", blades, radians(1.0)); }});
  const std::size_t samples = prescribed.h.front().size();
  require(prescribed.alpha.front().size() == samples, motion.pointer_to("alpha_deg") + "/0",
          "every history must have the same number (>= 4) of samples");
  require(static_cast<std::int64_t>(samples) * blades * 3 <= limits.max_output_values, "/motion",
          "the histories exceed the output limit");
  return prescribed;
}

}  // namespace

ForcesRequest read_forces_request(const nlohmann::json& body, const Limits& limits) {
  const ObjectReader request(body, "");
  const int blades = request.integer("blades", 1, limits.max_blades);
  ForcesRequest parsed;
  require_all({[&] { parsed.flow = read_flow(request); },
               [&] { parsed.motion = read_motion(request, blades, limits); },
               [&] { parsed.coupling = read_aero_coupling(request); },
               [&] { parsed.rotor = read_rotor_source(request, limits); }});
  answering_input_errors([&] { validate_scales(parsed.flow); });
  return parsed;
}

nlohmann::json forces_response(const ForcesRequest& request, const RotorRequest& rotor) {
  const PrescribedMotionForces forces =
      prescribed_motion_forces(rotor.aerodynamics, request.flow, request.motion, request.coupling);
  nlohmann::json histories = nlohmann::json::array();
  for (std::size_t n = 0; n < forces.blades.size(); ++n) {
    histories.push_back(
        {{"blade", n}, {"lift", forces.blades[n].lift}, {"moment", forces.blades[n].moment}});
  }
  return {{"t", forces.t}, {"blades", std::move(histories)}, {"warnings", rotor.warnings}};
}

nlohmann::json forces_document(const nlohmann::json& body, const Limits& limits, Store* store) {
  return answering_input_errors([&] {
    const ForcesRequest request = read_forces_request(body, limits);
    return forces_response(request, resolve_rotor(request.rotor, store));
  });
}

}  // namespace indicial::service
