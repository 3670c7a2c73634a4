// RunResult over the pipe from an isolated run's process to the parent (private to
// isolation.cpp): raw bytes, so the parent gets the child's doubles bitwise.
#pragma once

#include <cstdint>
#include <string>

#include "usvsim/simulation.hpp"

namespace usvsim::result_wire {

// The result as bytes, between two magic numbers.
std::string encode(const RunResult& r);

// The result back from encode's bytes; throws std::runtime_error on a truncated or garbled one.
RunResult decode(const std::string& s);

// Appends v's raw bytes (the frame's index and length).
void put_u64(std::string& s, uint64_t v);

}  // namespace usvsim::result_wire
