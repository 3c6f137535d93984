// Reads a text file line by line, gzip-compressed or not (zlib detects which), so recorded
// .ocl/.rcg/.rcl files can be replayed as the server wrote them.
#pragma once

#include <string>

namespace parallax::replay {

class GzLineReader {
 public:
  explicit GzLineReader(const std::string& path);
  ~GzLineReader();
  GzLineReader(const GzLineReader&) = delete;
  GzLineReader& operator=(const GzLineReader&) = delete;

  bool is_open() const { return file_ != nullptr; }
  // Next line without its newline; false at the end of the file (or on a read error).
  bool next(std::string& line);
  // Lines returned so far (the number of the last one).
  long line_number() const { return line_number_; }
  // A read error (e.g. a truncated gzip stream), empty when none.
  const std::string& error() const { return error_; }
  // The last line returned had no newline: the file ends in the middle of a line.
  bool last_line_unterminated() const { return unterminated_; }

 private:
  void* file_ = nullptr;  // gzFile
  char buf_[1 << 16];
  long line_number_ = 0;
  std::string error_;
  bool unterminated_ = false;
};

}  // namespace parallax::replay
