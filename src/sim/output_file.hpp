// A file the simulator writes as it runs (truth log, serial capture): text is buffered and
// written with whole write(2) calls on flush(), so a killed simulator leaves every flushed
// line whole. Does NOT write atomically: these files grow while a run goes on.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace kerf::sim {

// Opening or writing a file failed; what() names the file and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Usage: OutputFile f(path) (creates or truncates; throws OutputError), append() text or
// bytes, flush() when they must reach the file; the destructor flushes and closes.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void append(std::string_view data) { buffer_.append(data); }
  void flush();  // throws OutputError
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::string buffer_;
};

}  // namespace kerf::sim
