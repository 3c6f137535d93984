#include "replay/gz_line_reader.h"

#include <zlib.h>

#include <cstring>

namespace parallax::replay {

GzLineReader::GzLineReader(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f) gzbuffer(f, 1 << 17);
  file_ = f;
}

GzLineReader::~GzLineReader() {
  if (file_) gzclose(static_cast<gzFile>(file_));
}

bool GzLineReader::next(std::string& line) {
  line.clear();
  if (!file_) return false;
  auto f = static_cast<gzFile>(file_);
  for (;;) {
    if (!gzgets(f, buf_, sizeof buf_)) {
      int code = Z_OK;
      const char* msg = gzerror(f, &code);
      if (code != Z_OK && code != Z_STREAM_END && error_.empty())
        error_ = msg && *msg ? msg : "read error";
      if (line.empty()) return false;
      unterminated_ = true;
      ++line_number_;
      return true;
    }
    const std::size_t len = std::strlen(buf_);
    line.append(buf_, len);
    if (len > 0 && buf_[len - 1] == '\n') {
      line.pop_back();
      if (!line.empty() && line.back() == '\r') line.pop_back();
      ++line_number_;
      return true;
    }
  }
}

}  // namespace parallax::replay
