// Edit-distance suggestions ("did you mean ...?") for error messages.
#include "input/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace vfsim {

static std::string lower(const std::string& s) {
    std::string out = s;
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Optimal string alignment distance: Levenshtein plus adjacent transpositions ("nu" vs "un" = 1),
// the commonest typing slip.
static std::size_t osa_distance(const std::string& a, const std::string& b) {
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[n][m];
}

std::vector<std::string> closest_names(const std::string& word, const std::vector<std::string>& candidates, int max) {
    if (max <= 0 || word.empty()) return {};
    const std::string w = lower(word);
    const std::size_t limit = std::max<std::size_t>(2, w.size() / 3);

    struct Hit {
        std::size_t distance;
        std::size_t order;
        const std::string* name;
    };
    std::vector<Hit> hits;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        const std::string& c = candidates[k];
        if (c.empty()) continue;
        bool seen = false;  // the same name listed twice is suggested once
        for (const Hit& h : hits) seen = seen || *h.name == c;
        if (seen) continue;
        const std::string cl = lower(c);
        const std::size_t dist = osa_distance(w, cl);
        const bool near = dist <= limit && dist < std::max(w.size(), cl.size());
        const bool prefix =
            w.size() >= 3 && cl.size() >= 3 && (cl.compare(0, w.size(), w) == 0 || w.compare(0, cl.size(), cl) == 0);
        if (near || prefix) hits.push_back({dist, k, &c});
    }
    std::stable_sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
        return a.distance != b.distance ? a.distance < b.distance : a.order < b.order;
    });
    std::vector<std::string> out;
    for (const Hit& h : hits) {
        if (out.size() >= static_cast<std::size_t>(max)) break;
        out.push_back(*h.name);
    }
    return out;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
    std::vector<std::string> best = closest_names(word, candidates);
    if (best.empty()) return "";
    // Only the nearest ones: "nuu" suggests 'nu', not also 'mu'.
    const std::string w = lower(word);
    const std::size_t nearest = osa_distance(w, lower(best.front()));
    std::erase_if(best, [&](const std::string& c) { return osa_distance(w, lower(c)) > nearest; });
    std::string s = "; did you mean ";
    for (std::size_t i = 0; i < best.size(); ++i) {
        if (i > 0) s += i + 1 == best.size() ? " or " : ", ";
        s += "'" + best[i] + "'";
    }
    return s + "?";
}

std::string join_names(const std::vector<std::string>& names, const std::string& sep) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) s += (i > 0 ? sep : "") + names[i];
    return s;
}

}  // namespace vfsim
