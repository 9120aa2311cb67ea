// "Did you mean …?" for misspelt words and names.
#pragma once

#include <string>
#include <vector>

namespace ctl {

// The candidate closest to `word` by edit distance, if close enough to be a
// plausible typo; empty otherwise.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace ctl
