#include "rotor_request.h"

#include <functional>

#include "fit_service.h"
#include "indicial/input_error.h"
#include "indicial/nondimensional_range.h"
#include "input_errors.h"
#include "store.h"
#include "violations.h"

namespace indicial::service {
namespace {

double positive(const ObjectReader& object, const char* key) {
  const double value = object.number(key);
  require(value > 0.0, object.pointer_to(key), "must be > 0");
  return value;
}

// The structure fields present in `object` replace those of `blade`.
void read_structure_fields(const ObjectReader& object, BladeProperties& blade, bool required) {
  auto field = [&](const char* key, double& value, bool must_be_positive) {
    if (!required && !object.has(key)) return;
    value = must_be_positive ? positive(object, key) : object.number(key);
  };
  field("mass", blade.mass, true);
  field("inertia", blade.inertia, true);
  field("cg_offset", blade.cg_offset, false);
  field("bending_stiffness", blade.bending_stiffness, true);
  field("torsion_stiffness", blade.torsion_stiffness, true);
}

}  // namespace

FlowConditions read_flow(const ObjectReader& request) {
  const ObjectReader flow = request.object("flow");
  return {positive(flow, "density"), positive(flow, "velocity"), positive(flow, "chord")};
}

BladeProperties read_structure(const ObjectReader& request) {
  BladeProperties blade;
  read_structure_fields(request.object("structure"), blade, true);
  return blade;
}

std::vector<BladeProperties> read_blade_properties(const ObjectReader& request, int blades) {
  std::vector<BladeProperties> properties(blades, read_structure(request));
  if (!request.has("mistuning")) return properties;
  const nlohmann::json& mistuning = request.at("mistuning");
  const std::string pointer = request.pointer_to("mistuning");
  require(mistuning.is_array(), pointer, "must be an array");
  // Every entry is read, so that the faults of all of them are listed together.
  std::vector<bool> seen(blades, false);
  std::vector<std::function<void()>> entries;
  for (std::size_t i = 0; i < mistuning.size(); ++i) {
    entries.push_back([&, i] {
      const ObjectReader entry(mistuning[i], pointer + "/" + std::to_string(i));
      const int blade = entry.integer("blade", 0, blades - 1);
      require(!seen[blade], entry.pointer_to("blade"), "names a blade already mistuned");
      seen[blade] = true;
      read_structure_fields(entry, properties[blade], false);
    });
  }
  require_all(entries);
  return properties;
}

InterbladeCoupling read_interblade_coupling(const ObjectReader& request, int blades) {
  InterbladeCoupling coupling;
  if (!request.has("coupling")) return coupling;
  const ObjectReader object = request.object("coupling");
  const auto per_interface = [&](const char* key, std::vector<double>& values) {
    if (!object.has(key)) return;
    values =
        object.at(key).is_number() ? std::vector<double>{object.number(key)} : object.numbers(key);
    require(!values.empty(), object.pointer_to(key), "needs at least one value");
  };
  per_interface("bending_stiffness", coupling.bending_stiffness);
  per_interface("torsion_stiffness", coupling.torsion_stiffness);
  per_interface("bending_damping", coupling.bending_damping);
  per_interface("torsion_damping", coupling.torsion_damping);
  if (object.has("stiffness_matrix")) {
    const nlohmann::json& rows = object.at("stiffness_matrix");
    const std::string pointer = object.pointer_to("stiffness_matrix");
    const auto size = static_cast<Eigen::Index>(2 * blades);
    require(rows.is_array() && rows.size() == static_cast<std::size_t>(size), pointer,
            "must be an array of 2B = " + std::to_string(size) + " rows");
    coupling.stiffness_matrix.resize(size, size);
    for (Eigen::Index r = 0; r < size; ++r) {
      const std::string row_pointer = pointer + "/" + std::to_string(r);
      require(rows[r].is_array() && rows[r].size() == static_cast<std::size_t>(size), row_pointer,
              "must be an array of 2B = " + std::to_string(size) + " numbers");
      for (Eigen::Index c = 0; c < size; ++c) {
        coupling.stiffness_matrix(r, c) =
            finite_number(rows[r][c], row_pointer + "/" + std::to_string(c));
      }
    }
  }
  answering_input_errors([&] { blade_space_coupling(coupling, blades); });
  return coupling;
}

bool couples_waves(const InterbladeCoupling& coupling, int blades) {
  return !coupling.none() && !blade_space_coupling(coupling, blades).uniform;
}

bool read_aero_coupling(const ObjectReader& request) {
  if (!request.has("aero")) return true;
  return request.object("aero").boolean_or("coupling", true);
}

void check_nondimensional(const std::vector<BladeProperties>& blades, const FlowConditions& flow) {
  answering_input_errors([&] { validate_scales(flow); });
  // The nominal blade, then each blade that differs from it: the faults of all of them.
  std::vector<std::function<void()>> checks;
  for (std::size_t n = 0; n < blades.size(); ++n) {
    if (n > 0 && blades[n] == blades.front()) continue;
    checks.push_back([&, n] {
      try {
        validate_nondimensional(blades[n], flow);
      } catch (const InputError& error) {
        if (n == 0) throw RequestError("/" + error.field(), error.what());
        throw RequestError("/mistuning", "blade " + std::to_string(n) + ": " + error.what());
      }
    });
  }
  require_all(checks);
}

bool is_mistuned(const std::vector<BladeProperties>& blades) {
  for (const BladeProperties& blade : blades) {
    if (!(blade == blades.front())) return true;
  }
  return false;
}

RotorSource read_rotor_source(const ObjectReader& request, const Limits& limits) {
  RotorSource source;
  source.cascade = read_cascade(request);
  source.blades = request.integer("blades", 1, limits.max_blades);
  if (request.has("fit_id")) {
    require(!request.has("fit"), request.pointer_to("fit_id"),
            "give either fit or fit_id, not both");
    source.fit_id = request.string("fit_id");
  } else {
    source.fit = fit_request_for_rotor(request, source.cascade, source.blades);
    check_compressible_fit_rows(*source.fit, limits);
  }
  return source;
}

namespace {

// The stored fit document of source.fit_id.
nlohmann::json stored_fit_of(const RotorSource& source, const Store* store) {
  const std::string pointer = "/fit_id";
  require(store != nullptr, pointer, "needs the fit cache (--db) to look the fit up");
  const auto stored = store->find_fit(*source.fit_id);
  if (!stored) throw RequestError(404, "Unknown fit", {{pointer, "no stored fit has this id"}});
  return nlohmann::json::parse(stored->body);
}

}  // namespace

std::optional<RotorAeroModel> check_rotor_source(const RotorSource& source, const Store* store) {
  if (!source.fit_id) return std::nullopt;
  const nlohmann::json document = stored_fit_of(source, store);
  if (source.cascade.geometry.mach > 0.0) require_fits_meet_tolerance(document, "/fit_id");
  return rotor_model_from_fit_document(document, source.blades, "/fit_id");
}

RotorRequest resolve_rotor(const RotorSource& source, Store* store) {
  RotorRequest rotor;
  rotor.cascade = source.cascade;
  rotor.blades = source.blades;
  const nlohmann::json document =
      source.fit_id ? stored_fit_of(source, store) : obtain_fit(*source.fit, store).document;
  const std::string pointer = source.fit_id ? "/fit_id" : "/fit";
  // A compressible rotor marches only with fits that meet their tolerance.
  if (source.cascade.geometry.mach > 0.0) require_fits_meet_tolerance(document, pointer);
  rotor.aerodynamics = rotor_model_from_fit_document(document, source.blades, pointer);
  rotor.warnings = fit_warnings(document);
  rotor.fit_k_max = document.value(nlohmann::json::json_pointer("/fit/k_max"), 0.0);
  return rotor;
}

RotorRequest read_rotor_request(const ObjectReader& request, const Limits& limits, Store* store) {
  return resolve_rotor(read_rotor_source(request, limits), store);
}

}  // namespace indicial::service
