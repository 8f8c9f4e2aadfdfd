// "Did you mean ...?": the known word closest to a misspelt one, for the messages about an
// unknown config key or command-line flag.
//   edit_distance(a, b): Levenshtein distance (insertions, deletions, substitutions), with a
//              transposition of two neighbours counting one (Damerau's restricted form).
//   closest(word, known): the known word at the smallest distance, if that distance is at
//              most max(1, length / 3) of the word (so "duraton" finds "duration", "xyz"
//              nothing); ties go to the first in `known`. "" if none is close.
//   did_you_mean(word, known): "did you mean 'duration'? " for messages, "" if none is close.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace snake {

inline std::size_t edit_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i)
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[n][m];
}

inline std::string closest(const std::string& word, const std::vector<std::string>& known) {
    const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
    std::string best;
    std::size_t best_d = limit + 1;
    for (const std::string& k : known) {
        if (k.size() > word.size() + limit || word.size() > k.size() + limit) continue;
        const std::size_t dist = edit_distance(word, k);
        if (dist < best_d) {
            best_d = dist;
            best = k;
        }
    }
    return best;
}

inline std::string did_you_mean(const std::string& word, const std::vector<std::string>& known) {
    const std::string c = closest(word, known);
    return c.empty() ? std::string() : "did you mean '" + c + "'? ";
}

}  // namespace snake
