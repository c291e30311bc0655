#pragma once
// Paths and helpers the tests share: the source tree, the seakeep executable, scratch folders.
#include <filesystem>
#include <string>

namespace seakeep::testing {

std::filesystem::path source_dir();
std::filesystem::path executable();
/// A new empty folder under the system temporary directory, unique to this test.
std::filesystem::path scratch_dir(const std::string& name);

struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr together
};
/// Runs the seakeep executable with `arguments` (a shell-quoted string).
CommandResult run_seakeep(const std::string& arguments);

/// A path single-quoted for the shell command line of run_seakeep.
std::string quoted(const std::filesystem::path& path);
/// The whole file as text (empty if it cannot be read).
std::string read_all(const std::filesystem::path& path);

/// Writes `text` to `path`, creating folders.
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace seakeep::testing
