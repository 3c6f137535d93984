#include "rcss/sexp.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace parallax::rcss {

bool SExp::is_list_headed(std::string_view h) const {
  return is_list() && !items.empty() && items.front().is_atom() && items.front().text == h;
}

std::string_view SExp::head() const {
  if (!is_list() || items.empty() || !items.front().is_atom()) return {};
  return items.front().text;
}

std::optional<double> SExp::number() const {
  if (!is_atom() || text.empty()) return std::nullopt;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end != begin + text.size() || !std::isfinite(v)) return std::nullopt;
  // Underflow (the server prints denormals such as 1.0457e-308) is a number near zero; overflow
  // is not a number the server would send.
  if (errno == ERANGE && std::fabs(v) >= 1.0) return std::nullopt;
  // strtod also accepts "inf", "nan" and hex; the server never prints those.
  for (char c : text) {
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E'))
      return std::nullopt;
  }
  return v;
}

std::optional<int> SExp::integer() const {
  const auto v = number();
  if (!v || std::floor(*v) != *v || std::fabs(*v) > 2.0e9) return std::nullopt;
  return static_cast<int>(*v);
}

namespace {

class Reader {
 public:
  Reader(std::string_view text, const SExpLimits& limits) : s_(text), limits_(limits) {}

  SExpResult read() {
    SExpResult r;
    skip_space();
    if (pos_ >= s_.size() || s_[pos_] != '(') {
      r.error = "message does not start with '('";
      return r;
    }
    SExp e;
    if (!read_list(e, 0)) {
      r.error = error_;
      return r;
    }
    skip_space();
    if (pos_ != s_.size()) {
      r.error = "trailing characters after the message";
      return r;
    }
    r.value = std::move(e);
    return r;
  }

 private:
  void skip_space() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r' ||
            s_[pos_] == '\0'))
      ++pos_;
  }

  bool fail(const char* what) {
    error_ = what;
    return false;
  }

  bool read_list(SExp& out, std::size_t depth) {
    if (depth >= limits_.max_depth) return fail("nesting too deep");
    out.kind = SExp::Kind::kList;
    ++pos_;  // '('
    for (;;) {
      skip_space();
      if (pos_ >= s_.size()) return fail("unbalanced parentheses: missing ')'");
      const char c = s_[pos_];
      if (c == ')') {
        ++pos_;
        return true;
      }
      SExp item;
      if (c == '(') {
        if (!read_list(item, depth + 1)) return false;
      } else if (c == '"') {
        if (!read_string(item)) return false;
      } else {
        if (!read_atom(item)) return false;
      }
      out.items.push_back(std::move(item));
    }
  }

  bool read_string(SExp& out) {
    out.kind = SExp::Kind::kString;
    const std::size_t close = s_.find('"', pos_ + 1);
    if (close == std::string_view::npos) return fail("unterminated string");
    out.text = std::string(s_.substr(pos_ + 1, close - pos_ - 1));
    pos_ = close + 1;
    return true;
  }

  bool read_atom(SExp& out) {
    out.kind = SExp::Kind::kAtom;
    const std::size_t start = pos_;
    while (pos_ < s_.size()) {
      const char c = s_[pos_];
      if (c == '(' || c == ')' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\0' ||
          c == '"')
        break;
      const auto uc = static_cast<unsigned char>(c);
      if (uc < 0x20 || uc >= 0x7f) return fail("non-printable byte in message");
      ++pos_;
    }
    out.text = std::string(s_.substr(start, pos_ - start));
    return true;
  }

  std::string_view s_;
  SExpLimits limits_;
  std::size_t pos_ = 0;
  std::string error_;
};

}  // namespace

SExpResult read_sexp(std::string_view text, const SExpLimits& limits) {
  if (text.size() > limits.max_length) {
    SExpResult r;
    r.error = "message longer than " + std::to_string(limits.max_length) + " bytes";
    return r;
  }
  return Reader(text, limits).read();
}

std::string to_string(const SExp& e) {
  switch (e.kind) {
    case SExp::Kind::kAtom:
      return e.text;
    case SExp::Kind::kString:
      return "\"" + e.text + "\"";
    case SExp::Kind::kList: {
      std::string s = "(";
      for (std::size_t i = 0; i < e.items.size(); ++i) {
        if (i) s += ' ';
        s += to_string(e.items[i]);
      }
      return s + ")";
    }
  }
  return {};
}

}  // namespace parallax::rcss
