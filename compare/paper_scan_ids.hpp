#pragma once
// The ids of the paper's scans, each written once: the plan that runs them (compare/paper_plan.cpp)
// and the claims that read them (compare/paper_claims_*.cpp) name them through these, so a claim
// cannot read a scan under a misspelt id. An id is also the scan's file stem under data/.
#include <string>

namespace vgas::compare::scan_id {

inline const std::string gravity_rv = "gravity_rv";          // Fig. 2b, 4d
inline const std::string gravity_r095 = "gravity_r095";      // Fig. 2c, 4c
inline const std::string gravity_r070 = "gravity_r070";      // Fig. 2d
inline const std::string nogravity_r095 = "nogravity_r095";  // Fig. 4a
inline const std::string nogravity_rv = "nogravity_rv";      // Fig. 4b
inline const std::string gravity_rv_g19_6 = "gravity_rv_g19.6";      // Sec. 3.1, stronger gravity
inline const std::string gravity_r095_g19_6 = "gravity_r095_g19.6";
inline const std::string resonance_g9_8 = "resonance_g9.8";          // Sec. 3.1, the resonance (quick grid)
inline const std::string resonance_g22_05 = "resonance_g22.05";      // the resonance with g x 2.25, f x 1.5
inline const std::string fig3a = "fig3a";                            // Fig. 3a, 3b (snapshots, profiles)
inline const std::string fig3b = "fig3b";                            // Fig. 3c (r = 0.7)
inline const std::string check_f20 = "check_f20";                    // Sec. 3.3: f x 10 ...
inline const std::string check_f200_A2_5mm = "check_f200_A2.5mm";    // ... at the same V
inline const std::string check_f200_A0_25mm = "check_f200_A0.25mm";  // ... at the same Gamma
// Families, one scan per value appended to the prefix (e.g. "check_gap_0.015").
inline const std::string check_gap = "check_gap_";
inline const std::string check_gap_r095 = "check_gap_r095_";
inline const std::string check_rt = "check_rt_";
inline const std::string check_width = "check_width_";
inline const std::string check_width_r095 = "check_width_r095_";

}  // namespace vgas::compare::scan_id
