#include "apps/srps/command_suggestion.hpp"

#include <algorithm>
#include <cstddef>

namespace srps::app {
namespace {

// Edit distance counting an insertion, a deletion, a substitution or a swap of two neighbouring
// letters as one edit each (optimal string alignment): "plna" is one edit from "plan".
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

}  // namespace

std::string unknownCommandMessage(const std::string& word, const std::vector<std::string>& names) {
  std::string message = "unknown command '" + word + "'";
  std::string nearest;
  std::size_t best = word.size() + 1;
  for (const std::string& name : names) {
    const std::size_t distance = editDistance(word, name);
    if (distance < best) {
      best = distance;
      nearest = name;
    }
  }
  const bool close = !nearest.empty() && best <= std::max<std::size_t>(1, nearest.size() / 3);
  message += close ? "; did you mean '" + nearest + "'? The commands are:" : ". The commands are:";
  for (const std::string& name : names) message += " " + name;
  return message;
}

}  // namespace srps::app
