#include "compiler/syntax/spelling.h"

#include <algorithm>

namespace ctl {

// Edits to turn a into b: insert, delete, replace, or swap two adjacent letters
// (optimal string alignment), so that 'cheif' is one typo from 'chief'.
static size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t bestD = word.size() / 3 + 1;  // allow about one typo per three letters
  if (word.size() > 64) return best;
  for (const auto& c : candidates) {
    size_t d = editDistance(word, c);
    if (d < bestD || (d == bestD && !best.empty() && c < best && d > 0)) {
      if (d < bestD || best.empty()) {
        bestD = d;
        best = c;
      }
    }
  }
  return best;
}

}  // namespace ctl
