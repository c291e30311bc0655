#include "support/test_paths.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

namespace seakeep::testing {

std::filesystem::path source_dir() { return SEAKEEP_SOURCE_DIR; }
std::filesystem::path executable() { return SEAKEEP_EXECUTABLE; }

std::filesystem::path scratch_dir(const std::string& name) {
  std::random_device device;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("seakeep-test-" + name + "-" + std::to_string(device()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

CommandResult run_seakeep(const std::string& arguments) {
  std::string command = "'";
  command.append(executable().string()).append("' ").append(arguments).append(" 2>&1");
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  CommandResult result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string quoted(const std::filesystem::path& path) {
  // Appended, not an operator+ chain: GCC 12 warns falsely (-Wrestrict) on those.
  std::string text = "'";
  text += path.string();
  text += '\'';
  return text;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace seakeep::testing
