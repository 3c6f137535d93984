#include "rcss/landmarks.h"

#include <map>
#include <vector>

namespace parallax::rcss {

namespace {

std::vector<Landmark> build_landmarks() {
  std::vector<Landmark> v;
  auto add = [&](std::string name, double x, double y) { v.push_back({std::move(name), {x, y}}); };
  add("f c", 0, 0);
  add("f c t", 0, -34);
  add("f c b", 0, 34);
  add("f l t", -52.5, -34);
  add("f l b", -52.5, 34);
  add("f r t", 52.5, -34);
  add("f r b", 52.5, 34);
  add("g l", -52.5, 0);
  add("g r", 52.5, 0);
  add("f g l t", -52.5, -7.01);
  add("f g l b", -52.5, 7.01);
  add("f g r t", 52.5, -7.01);
  add("f g r b", 52.5, 7.01);
  add("f p l t", -36, -20.16);
  add("f p l c", -36, 0);
  add("f p l b", -36, 20.16);
  add("f p r t", 36, -20.16);
  add("f p r c", 36, 0);
  add("f p r b", 36, 20.16);
  add("f t 0", 0, -39);
  add("f b 0", 0, 39);
  add("f l 0", -57.5, 0);
  add("f r 0", 57.5, 0);
  for (int n = 10; n <= 50; n += 10) {
    const std::string s = std::to_string(n);
    add("f t l " + s, -n, -39);
    add("f t r " + s, n, -39);
    add("f b l " + s, -n, 39);
    add("f b r " + s, n, 39);
  }
  for (int n = 10; n <= 30; n += 10) {
    const std::string s = std::to_string(n);
    add("f l t " + s, -57.5, -n);
    add("f l b " + s, -57.5, n);
    add("f r t " + s, 57.5, -n);
    add("f r b " + s, 57.5, n);
  }
  return v;
}

const std::vector<Landmark>& landmarks() {
  static const std::vector<Landmark> v = build_landmarks();
  return v;
}

}  // namespace

std::optional<int> landmark_index(std::string_view name) {
  static const std::map<std::string, int, std::less<>> index = [] {
    std::map<std::string, int, std::less<>> m;
    const auto& v = landmarks();
    for (int i = 0; i < static_cast<int>(v.size()); ++i) m[v[i].name] = i;
    return m;
  }();
  const auto it = index.find(name);
  if (it == index.end()) return std::nullopt;
  return it->second;
}

const Landmark& landmark(int index) { return landmarks().at(static_cast<std::size_t>(index)); }
int landmark_count() { return static_cast<int>(landmarks().size()); }

}  // namespace parallax::rcss
