#include "gyroprint/emdav/recommend_level.hpp"

#include <algorithm>
#include <cstdio>

#include "gyroprint/emdav/emdav.hpp"

namespace gp {

LevelRecommendation recommend_denoising_level(const std::vector<LevelResult>& levels,
                                              double fraction) {
    LevelRecommendation rec;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "first IMF level from which every level's peak Allan variance is below %g%% of "
                  "the largest IMF peak",
                  fraction * 100);
    rec.criterion = buf;
    if (levels.size() < 2) return rec;

    std::vector<double> peak(levels.size(), 0.0);
    double largest = 0;
    for (std::size_t k = 1; k < levels.size(); ++k) {
        for (const auto& p : levels[k].curve) peak[k] = std::max(peak[k], p.dev * p.dev);
        largest = std::max(largest, peak[k]);
    }
    int level = int(levels.size()) - 1;   // fallback: only the last level is kept
    for (int k = int(levels.size()) - 1; k >= 1; --k) {
        if (peak[std::size_t(k)] < fraction * largest)
            level = k;
        else
            break;
    }
    rec.level = level;
    return rec;
}

}   // namespace gp
