#pragma once
// A check, before a large dense system is allocated, that the machine can hold it: without
// it a grid a little too fine ends in the kernel's out-of-memory kill after minutes of
// work, with no message.
#include <cstddef>
#include <optional>
#include <string>

namespace seakeep {

/// Memory the system can give this process now without swapping (MemAvailable of
/// /proc/meminfo), in bytes; nullopt where that is not known.
std::optional<std::size_t> available_memory_bytes();

/// Bytes of `count` dense real (8-byte) matrices of rows x columns.
std::size_t dense_matrix_bytes(std::size_t rows, std::size_t columns, std::size_t count = 1);

/// Throws ResourceError when `bytes` exceed the available memory; `what` names the
/// allocation and `remedy` says how to make it smaller. Does nothing where the available
/// memory is unknown.
void require_memory(std::size_t bytes, const std::string& what, const std::string& remedy);

}  // namespace seakeep
