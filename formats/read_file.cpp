#include "formats/read_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "formats/input_error.hpp"

namespace kerf::formats {

std::string read_file_bytes(const std::string& path, const ReadFailureWords& words) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", words.directory);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string(words.cannot_open) + std::strerror(errno));
  // A regular file in one read of its size: a stream copied through an ostringstream grew and
  // copied a 19 MB SVG three times (14 % of its read). Whatever the size missed (a file that
  // grows, or no size: a pipe) is read to the end after it.
  std::string bytes;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0) {
    bytes.resize(static_cast<size_t>(size));
    in.read(bytes.data(), static_cast<std::streamsize>(size));
    bytes.resize(static_cast<size_t>(in.gcount()));
  }
  if (in.good()) bytes.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "", words.read_error);
  return bytes;
}

}  // namespace kerf::formats
