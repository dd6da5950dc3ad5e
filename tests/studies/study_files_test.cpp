// Every study shipped in studies/ parses with parse_study; where its device
// is registered it also passes the engine's full check (ranges, fixed
// parameters, a valid case built for it).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "wecopt/optimizer/study_error.hpp"
#include "wecopt/server/device_builder.hpp"
#include "wecopt/server/study_engine.hpp"

namespace wecopt::server {

TEST(StudyFiles, EveryShippedStudyParses) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(WECOPT_STUDIES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    names.insert(entry.path().filename().string());
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path());
    const nlohmann::json j = nlohmann::json::parse(in);
    try {
      const opt::StudySpec spec = opt::parse_study(j);
      if (find_device_builder(spec.device)) validate_study(j, 10000);
    } catch (const opt::StudyError& e) {
      ADD_FAILURE() << e.what();
    }
  }
  // The thesis' studies (issue 7): the test fails if one goes missing.
  for (const char* f : {"owc_table_5_2_grid.json", "owc_table_5_3_chamfers.json", "owc_table_5_4.json",
                        "overtopping_slope_sweep.json", "owc_surrogate_T6.json", "owc_surrogate_T8.json",
                        "owc_surrogate_T10.json", "tank_depth_grid.json", "point_absorber_bpto_sweep.json",
                        "point_absorber_bpto_optimisation.json"})
    EXPECT_TRUE(names.count(f)) << f << " is missing from studies/";
}

}  // namespace wecopt::server
