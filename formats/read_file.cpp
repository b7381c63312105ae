#include "formats/read_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "formats/input_error.hpp"

namespace kerf::formats {

std::string read_file_bytes(const std::string& path, const ReadFailureWords& words) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", words.directory);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string(words.cannot_open) + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path, "", words.read_error);
  return s.str();
}

}  // namespace kerf::formats
