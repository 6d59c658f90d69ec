// Opening a run on the station (station/campaign.hpp): a new record with the plan's text and the
// station file's, the run and the station leased; a resume refused for a run that is not there,
// one that is complete, or on another station file unless allowed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "accelcal/core/file.hpp"
#include "accelcal/station/campaign.hpp"
#include "error_message.hpp"
#include "scratch.hpp"

namespace accelcal::station {
namespace {

std::string source(const std::string& relative) {
  return std::string(ACCELCAL_SOURCE_DIR) + "/" + relative;
}

std::string fresh_db(const std::string& name) {
  const std::string path = testing::scratch_path(name);
  std::filesystem::remove(path);
  return path;
}

CampaignOptions seed_request() {
  CampaignOptions r;
  r.plan_path = source("examples/station/campaign-001.toml");
  r.station_path = source("examples/station/simulated-001.toml");
  return r;
}

// examples/station/campaign-001.toml: 8 runs of the four positions, 10 readings each.
TEST(Campaign, ANewRunIsRecordedWithItsPlanAndStation) {
  store::Store db(fresh_db("campaign-new.db"), store::Access::create);
  const Campaign c = open_campaign(db, seed_request());
  EXPECT_FALSE(c.resumed);
  EXPECT_GT(c.run.id, 0);
  EXPECT_EQ(c.run.planned_readings, 8 * 4 * 10);
  const auto stored = db.run(c.run.id);
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->plan_text, file::read_text(seed_request().plan_path));
  EXPECT_EQ(stored->station_text, c.station.text);
  EXPECT_EQ(stored->unit, c.sequence.unit);
}

TEST(Campaign, AResumeIsRefusedWhereThereIsNothingToResume) {
  store::Store db(fresh_db("campaign-resume.db"), store::Access::create);
  CampaignOptions r;
  r.resume = 99;
  EXPECT_NE(testing::error_message([&] { open_campaign(db, r); }).find("no run 99 to resume"),
            std::string::npos);
  const long id = open_campaign(db, seed_request()).run.id;
  db.set_status(id, store::RunStatus::complete, "");
  r.resume = id;
  EXPECT_NE(testing::error_message([&] { open_campaign(db, r); }).find("is complete"),
            std::string::npos);
}

// A station file other than the run's: refused unless asked for, then an event of the run.
TEST(Campaign, AnotherStationFileOnlyWhenAskedFor) {
  store::Store db(fresh_db("campaign-station.db"), store::Access::create);
  const long id = open_campaign(db, seed_request()).run.id;
  db.set_status(id, store::RunStatus::interrupted, "test");
  const std::string moved = testing::scratch_path("moved-station.toml");
  {
    std::ofstream out(moved);
    out << file::read_text(seed_request().station_path) << "\n# moved\n";
  }
  CampaignOptions r;
  r.resume = id;
  r.station_path = moved;
  EXPECT_THROW(open_campaign(db, r), StationChangedError);
  r.station_changed = true;
  const Campaign c = open_campaign(db, r);
  EXPECT_TRUE(c.resumed);
  bool recorded = false;
  for (const auto& e : db.events(id)) recorded = recorded || e.kind == "station";
  EXPECT_TRUE(recorded);
}

}  // namespace
}  // namespace accelcal::station
