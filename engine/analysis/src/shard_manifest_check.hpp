// The checks of a shard.json (usvsim-bench-shard/3) before `bench merge` uses a value of it:
// every field present, of its type and in its range, as the scenario loader checks a scenario.
// Apart from bench_shard.cpp so that the fuzz target can drive it without the simulation.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace usvsim {

// Throws std::invalid_argument "FILE: FIELD: what is wrong" (FIELD as runs[3].metrics.motor_Ah)
// for the first bad field: a missing key, a wrong type, a number that is not an integer where
// one is needed (0.5, 2^70), a metric that is not a finite hex float or null ("nan", "inf"), a
// value out of its range (a run index outside planned_runs, more than max_runs planned).
void check_shard_manifest(const nlohmann::json& m, const std::string& file, size_t max_runs);

}  // namespace usvsim
