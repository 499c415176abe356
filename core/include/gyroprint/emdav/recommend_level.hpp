#pragma once
// Which decomposition level to denoise from (keep levels >= L plus the residue).
#include <string>
#include <vector>

namespace gp {

struct LevelResult;

struct LevelRecommendation {
    int level = 0;           // 0 when there are no IMFs
    std::string criterion;   // the rule, in words, with its threshold
};

// Rule: the first IMF level L such that the peak Allan variance of L and of every higher
// level is below `fraction` of the largest IMF peak. The levels below L hold the noise
// (the paper reads this off its Figure 5: "denoising effective from level 8 on" for the FOG).
LevelRecommendation recommend_denoising_level(const std::vector<LevelResult>& levels,
                                              double fraction = 0.01);

}   // namespace gp
