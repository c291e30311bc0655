#include "core/memory_budget.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace seakeep {

std::optional<std::size_t> available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream fields(line);
    std::string key;
    std::size_t kilobytes = 0;
    if (fields >> key >> kilobytes && key == "MemAvailable:") return kilobytes * 1024;
  }
  return std::nullopt;
}

std::size_t dense_matrix_bytes(std::size_t rows, std::size_t columns, std::size_t count) {
  return rows * columns * count * sizeof(double);
}

void require_memory(std::size_t bytes, const std::string& what, const std::string& remedy) {
  const std::optional<std::size_t> available = available_memory_bytes();
  if (!available || bytes <= *available) return;
  constexpr double gib = 1024.0 * 1024.0 * 1024.0;
  throw ResourceError(fmt::format("{} needs {:.1f} GiB of memory and this machine has {:.1f} GiB free; {}",
                                  what, double(bytes) / gib, double(*available) / gib, remedy));
}

}  // namespace seakeep
