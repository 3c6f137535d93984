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
  // Next line without its newline; false at the end of the file.
  bool next(std::string& line);

 private:
  void* file_ = nullptr;  // gzFile
  char buf_[1 << 16];
};

}  // namespace parallax::replay
