#include "parkstack/scenarios/load.hpp"

#include <fstream>
#include <sstream>

#include "parkstack/core/error.hpp"

namespace parkstack::scenarios {

std::string read_text_file(const std::filesystem::path& file) {
  const std::string where = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) throw core::InputError(where, "", "no such file");
  if (std::filesystem::is_directory(status)) throw core::InputError(where, "", "is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError(where, "", "cannot be opened for reading (permission denied?)");
  constexpr std::uintmax_t max_bytes = 64u << 20;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > max_bytes) throw core::InputError(where, "", "larger than 64 MiB");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

ScenarioFile load_file(const std::filesystem::path& file) {
  const std::string where = file.string();
  const std::string ext = file.extension().string();
  ScenarioFile out;
  if (ext == ".json") out = parse_json_file(read_text_file(file), where);
  else if (ext == ".csv") out = parse_tpcap_file(read_text_file(file), where);
  else if (std::error_code ec; std::filesystem::is_directory(file, ec))
    throw core::InputError(where, "", "is a directory, not a file");
  else if (!std::filesystem::exists(file, ec)) throw core::InputError(where, "", "no such file");
  else throw core::InputError(where, "", "unknown extension '" + ext + "' (expected .json or .csv)");
  if (out.scenario.name.empty()) out.scenario.name = file.stem().string();
  return out;
}

core::Scenario load(const std::filesystem::path& file) { return load_file(file).scenario; }

}  // namespace parkstack::scenarios
