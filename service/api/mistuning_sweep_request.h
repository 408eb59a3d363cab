// `indicial sweep` (and its plan/run/merge tasks): the statistics of a rotor over many mistuning
// patterns. The request is a stability request without "mistuning", with a "distribution" of
// mistuning (seeded random draws or listed patterns) and, optionally, the "forcing" and
// "frequency" of a forced response whose magnification each sample reports.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "indicial/mistuning_sweep.h"
#include "rotor_request.h"
#include "service_limits.h"

namespace indicial::service {

// The most samples one sweep may have, and the most blades (each sample's stability is a dense
// eigen-solve of the whole rotor, O(B^3): 0.3 s at B = 24, 9 s at B = 64).
inline constexpr int kMaxSweepSamples = 1000000;
inline constexpr int kMaxSweepBlades = 48;

struct MistuningSweepRequest {
  RotorSource rotor;
  MistuningSweep sweep;
};

// Reads and checks the request, listing every violation (422 with the pointer to each field);
// reads no store, computes nothing.
MistuningSweepRequest read_mistuning_sweep_request(const nlohmann::json& body,
                                                   const Limits& limits);

// One sample's record, as a task writes it, and back (numbers round-trip exactly).
nlohmann::json sample_json(const SweepSample& sample);
SweepSample sample_from_json(const nlohmann::json& record);

// The tuned rotor's least-damped mode: least_damping_ratio, least_damped_frequency_hz, flutter.
nlohmann::json tuned_json(const TunedReference& tuned);

// The statistics document: the tuned rotor (tuned_json), the distributions, the probability of
// flutter, the magnification against Whitehead's bound and the worst sample with its pattern and
// the "mistuning" list that reproduces it in a stability request.
nlohmann::json sweep_statistics_json(const MistuningSweep& sweep, const nlohmann::json& tuned,
                                     const SweepStatistics& statistics,
                                     const nlohmann::json& warnings);

// The whole sweep in this process: read, resolve the rotor, run every sample, reduce.
nlohmann::json mistuning_sweep_document(const nlohmann::json& body, const Limits& limits,
                                        Store* store);

}  // namespace indicial::service
