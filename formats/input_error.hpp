// The one error type for bad input, kept apart from the drawing model so that programs which
// read only kerf's own text formats (kerf-run, kerf-sim, kerf diff) need no geometry code.
#pragma once

#include <stdexcept>
#include <string>

namespace kerf::formats {

// Bad input: names the file, where in it (entity, line, element; may be empty) and why.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string where, std::string reason);
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, where_, reason_;
};

}  // namespace kerf::formats
