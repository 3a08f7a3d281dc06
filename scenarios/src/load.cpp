#include "parkstack/scenarios/load.hpp"

#include <fstream>
#include <sstream>

#include "parkstack/core/error.hpp"

namespace parkstack::scenarios {

std::string read_text_file(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw core::InputError(where, "", "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(where, "", "cannot be opened for reading");
  constexpr std::uintmax_t max_bytes = 64u << 20;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > max_bytes) throw core::InputError(where, "", "larger than 64 MiB");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

core::Scenario load(const std::filesystem::path& file) {
  const std::string where = file.string();
  const std::string ext = file.extension().string();
  core::Scenario s;
  if (ext == ".json") s = parse_json(read_text_file(file), where);
  else if (ext == ".csv") s = parse_tpcap(read_text_file(file), where);
  else throw core::InputError(where, "", "unknown extension '" + ext + "' (expected .json or .csv)");
  if (s.name.empty()) s.name = file.stem().string();
  return s;
}

}  // namespace parkstack::scenarios
