// "Did you mean ...?" for misspelt keys, tables and values.
//
// Thread-safety: pure function.
#pragma once

#include <string_view>
#include <vector>

namespace depthcap {

// The name in `names` closest to `word` by edit distance (letter case ignored; a
// swap of two neighbouring letters is one edit), when it is close enough to be a
// likely typo: at most 1 edit for words of up to 4 letters, 2 for longer ones; else a
// name that `word` (3 letters or more) abbreviates ("warn": "warning"). "" when none.
std::string_view ClosestName(std::string_view word, const std::vector<std::string_view>& names);

}  // namespace depthcap
