// The whole of a file as bytes, for the readers that parse from memory (DXF, SVG, trajectories).
// Each reader words its own errors, so the messages stay what users and tests know. It does NOT
// check sizes or existence beyond what opening says (each reader's limits are its own).
#pragma once

#include <string>

namespace kerf::formats {

// What the InputError says (its file is `path`, its place empty) when the path is a directory,
// when the file cannot be opened (followed by strerror(errno)) and when reading fails.
struct ReadFailureWords {
  const char* directory;    // "is a directory, not a drawing"
  const char* cannot_open;  // "cannot be read: "
  const char* read_error;   // "read error"
};

std::string read_file_bytes(const std::string& path, const ReadFailureWords& words);

}  // namespace kerf::formats
