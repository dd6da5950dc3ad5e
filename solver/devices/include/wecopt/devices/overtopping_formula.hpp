#pragma once
// The mean overtopping rate predicted for steep low-crested slopes, Table
// 4.1 with (4.1)-(4.4) (Victor & Troch 2012; van der Meer & Bruce 2014):
// q / sqrt(g Hm0^3) as a function of cot(alpha) and Rc / Hm0.
#include <optional>
#include <string>

namespace wecopt::devices {

double overtopping_eq_4_1(double relative_freeboard);
double overtopping_eq_4_2(double cot_alpha, double relative_freeboard);
double overtopping_eq_4_3(double cot_alpha, double relative_freeboard);
double overtopping_eq_4_4(double relative_freeboard);

struct OvertoppingPrediction {
  double dimensionless_rate = 0;  // q / sqrt(g Hm0^3)
  std::string equation;           // "4.3", or "min(4.3, 4.4)" in the transition column
};

// Table 4.1: rows Rc/Hm0 in [0, 0.8] and (0.8, 2.0]; columns cot(alpha) in
// [0, 1.43], (1.43, 1.73), [1.73, 2.75]. Outside the table: nullopt.
std::optional<OvertoppingPrediction> predicted_overtopping(double cot_alpha, double relative_freeboard);

}  // namespace wecopt::devices
