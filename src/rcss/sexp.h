// A small, defensive reader for the S-expressions rcssserver sends: lists, bare atoms and
// double-quoted strings. It never throws; malformed input yields an error string instead.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace parallax::rcss {

struct SExp {
  enum class Kind { kAtom, kString, kList };
  Kind kind = Kind::kAtom;
  std::string text;          // atom or string contents (quotes stripped)
  std::vector<SExp> items;   // list members

  bool is_list() const { return kind == Kind::kList; }
  bool is_atom() const { return kind == Kind::kAtom; }
  bool is_string() const { return kind == Kind::kString; }
  // True for a list whose first member is the atom `head`.
  bool is_list_headed(std::string_view head) const;
  // The first member's atom text of a list, or "" when there is none.
  std::string_view head() const;
  // Parses an atom as a number; nullopt for lists, strings, or non-numeric text.
  std::optional<double> number() const;
  std::optional<int> integer() const;
};

struct SExpResult {
  std::optional<SExp> value;
  std::string error;  // empty on success
};

// Limits that keep hostile input from costing more than a normal message would.
struct SExpLimits {
  std::size_t max_depth = 16;
  std::size_t max_length = 65536;
};

// Reads exactly one S-expression list from `text`; trailing NULs and whitespace are allowed,
// anything else after the closing parenthesis is an error.
SExpResult read_sexp(std::string_view text, const SExpLimits& limits = {});

// Prints an S-expression back in server syntax (strings re-quoted).
std::string to_string(const SExp& e);

}  // namespace parallax::rcss
