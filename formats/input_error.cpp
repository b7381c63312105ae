#include "formats/input_error.hpp"

namespace kerf::formats {
namespace {

std::string describe(const std::string& file, const std::string& where, const std::string& reason) {
  std::string s = file;
  if (!where.empty()) s += ": " + where;
  return s + ": " + reason;
}

}  // namespace

InputError::InputError(std::string file, std::string where, std::string reason)
    : std::runtime_error(describe(file, where, reason)),
      file_(std::move(file)),
      where_(std::move(where)),
      reason_(std::move(reason)) {}

}  // namespace kerf::formats
