#pragma once
// The ids of the paper's scans, each written once: the plan that runs them (compare/paper_plan.cpp)
// and the claims that read them (compare/paper_claims_*.cpp) name them through these, so a claim
// cannot read a scan under a misspelt id. An id is also the scan's file stem under data/.
namespace vgas::compare::scan_id {

inline constexpr const char* gravity_rv = "gravity_rv";          // Fig. 2b, 4d
inline constexpr const char* gravity_r095 = "gravity_r095";      // Fig. 2c, 4c
inline constexpr const char* gravity_r070 = "gravity_r070";      // Fig. 2d
inline constexpr const char* nogravity_r095 = "nogravity_r095";  // Fig. 4a
inline constexpr const char* nogravity_rv = "nogravity_rv";      // Fig. 4b
inline constexpr const char* gravity_rv_g19_6 = "gravity_rv_g19.6";      // Sec. 3.1, stronger gravity
inline constexpr const char* gravity_r095_g19_6 = "gravity_r095_g19.6";
inline constexpr const char* resonance_g9_8 = "resonance_g9.8";          // Sec. 3.1, the resonance (quick grid)
inline constexpr const char* resonance_g22_05 = "resonance_g22.05";      // the resonance with g x 2.25, f x 1.5
inline constexpr const char* fig3a = "fig3a";                            // Fig. 3a, 3b (snapshots, profiles)
inline constexpr const char* fig3b = "fig3b";                            // Fig. 3c (r = 0.7)
inline constexpr const char* check_f20 = "check_f20";                    // Sec. 3.3: f x 10 ...
inline constexpr const char* check_f200_A2_5mm = "check_f200_A2.5mm";    // ... at the same V
inline constexpr const char* check_f200_A0_25mm = "check_f200_A0.25mm";  // ... at the same Gamma
// Families, one scan per value appended to the prefix (e.g. "check_gap_0.015").
inline constexpr const char* check_gap = "check_gap_";
inline constexpr const char* check_gap_r095 = "check_gap_r095_";
inline constexpr const char* check_rt = "check_rt_";
inline constexpr const char* check_width = "check_width_";
inline constexpr const char* check_width_r095 = "check_width_r095_";

}  // namespace vgas::compare::scan_id
