#pragma once
// A finished task as bytes and back, for results that travel between processes (the
// MPI runner's workers send them to the rank that stores them). Every number is copied
// bit for bit, so a stored run is the same whichever process ran it. A recording keeps
// only what the store writes of it: its frames, box sides, decisions and collisions.
// The bytes are cereal's binary archive (same-endian machines, as MPI's ranks are).
// decode() throws Error on bytes that are not a whole encoded result, and refuses a
// length longer than the bytes left before allocating it.
#include <string>

#include "experiments/store.hpp"

namespace swarmbench {

std::string encode_task_result(const TaskResult& result);
TaskResult decode_task_result(const std::string& bytes);

}  // namespace swarmbench
