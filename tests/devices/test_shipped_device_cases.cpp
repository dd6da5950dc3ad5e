// Every device case shipped in studies/cases/ (scripts/make_device_cases.py)
// parses as written, drives its flap from a waves section, and the
// device's wave (for P_i and lambda) is the waves section's wave.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "device_cases.hpp"
#include "wecopt/solver/monitor.hpp"
#include "wecopt/solver/paddle_motion.hpp"

using namespace wecopt;

TEST(ShippedDeviceCases, EveryDeviceCaseParsesWithAFlapDrivenByItsWaves) {
  int devices = 0;
  for (const auto& entry : std::filesystem::directory_iterator(WECOPT_CASES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    std::ifstream in(entry.path());
    const auto j = nlohmann::json::parse(in);
    if (!j.contains("device")) continue;
    ++devices;
    SCOPED_TRACE(entry.path().filename().string());
    ASSERT_TRUE(j.contains("waves"));
    EXPECT_EQ(j["device"]["paddle"]["motion"]["type"], "flap");
    EXPECT_EQ(j["waves"]["regular"]["height"], j["device"]["wave"]["H"]);
    EXPECT_EQ(j["waves"]["regular"]["period"], j["device"]["wave"]["T"]);
    const auto errors = device_case_errors(j);
    for (const auto& e : errors) ADD_FAILURE() << e.field << ": " << e.message;
    if (!errors.empty()) continue;
    const Case c = parse_device_case(j);
    int flaps = 0;
    for (const auto& w : c.walls)
      if (auto m = std::dynamic_pointer_cast<const PaddleMotion>(w.motion); m && m->kind() == PaddleKind::flap) {
        ++flaps;
        EXPECT_EQ(m->hinge().x, 0.0);
        EXPECT_EQ(m->hinge().z, 0.0);
      }
    EXPECT_EQ(flaps, 1);
    bool paddle_monitor = false;
    for (const auto& make : c.monitors) paddle_monitor = paddle_monitor || make(c)->name() == "paddle";
    EXPECT_TRUE(paddle_monitor);  // the waves section bound the flap
  }
  EXPECT_GE(devices, 7);  // OWC base d/20, d/40, chamfer cases 3, 4; overtopping 30, 45, 60 degrees
}
