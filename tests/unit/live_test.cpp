// The web view's arithmetic and guards: the time a running campaign still needs (live/eta.hpp),
// a stored run's document while it runs, and what `serve` accepts to listen on.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "accelcal/calibration/catalogue.hpp"
#include "accelcal/calibration/sequence.hpp"
#include "accelcal/core/error.hpp"
#include "accelcal/live/eta.hpp"
#include "accelcal/live/run_view_json.hpp"
#include "accelcal/serve/server.hpp"
#include "accelcal/store/store.hpp"
#include "scratch.hpp"

namespace accelcal {
namespace {

using std::chrono::seconds;

const utc::Instant t0 = *utc::parse("2026-12-22T08:00:00Z");

std::string at(double s) {
  return utc::format(
      t0 + std::chrono::duration_cast<utc::Instant::duration>(std::chrono::duration<double>(s)));
}

// Two set points of `per` steps each (25 °C, then 35 °C).
std::vector<calibration::Step> two_set_points(int per) {
  calibration::Sequence s;
  s.unit = "001";
  s.positions_deg = {0, 90, 180, 270};
  s.runs = per / 4;
  s.temperatures_C = {25, 35};
  return calibration::expand(s);
}

TEST(LiveEta, StepsAtTheirPaceWithoutSoaks) {
  std::vector<calibration::Step> steps(10);
  // 4 steps in 40 s: 6 left at 10 s each.
  const auto eta = live::remaining_s(steps, 4, {t0, 0}, {}, t0 + seconds(40));
  ASSERT_TRUE(eta);
  EXPECT_NEAR(*eta, 60.0, 1e-9);
  EXPECT_FALSE(live::remaining_s(steps, 0, {t0, 0}, {}, t0 + seconds(5)));  // no pace yet
  EXPECT_EQ(live::remaining_s(steps, 10, {t0, 0}, {}, t0 + seconds(90)), 0.0);
}

TEST(LiveEta, SoaksAheadAtTheMeanOfTheSoaksDone) {
  const auto steps = two_set_points(8);
  ASSERT_EQ(steps.size(), 16u);
  const std::vector<store::Event> events{
      {at(0), "chamber", "set point 25 degC"},
      {at(100), "chamber", "soaked at 25 degC (25.0100 degC read) after 100 s"},
  };
  const auto soaks = live::soaks_of(events);
  ASSERT_EQ(soaks.size(), 1u);
  // 2 steps in the 20 s after the soak: 10 s a step; 14 steps and the 35 °C soak (100 s) left.
  const auto eta = live::remaining_s(steps, 2, {t0, 0}, soaks, t0 + seconds(120));
  ASSERT_TRUE(eta);
  EXPECT_NEAR(*eta, 14 * 10.0 + 100.0, 1e-9);
}

TEST(LiveEta, TheSoakUnderWayCountsWhatIsLeftOfIt) {
  const auto steps = two_set_points(8);
  const std::vector<store::Event> events{
      {at(0), "chamber", "set point 25 degC"},
      {at(100), "chamber", "soaked at 25 degC (25.0100 degC read) after 100 s"},
      {at(180), "chamber", "set point 35 degC"},
  };
  // 8 steps in 80 s; the 35 °C soak began 30 s ago: 70 s of it left, then 8 steps at 10 s.
  const auto eta = live::remaining_s(steps, 8, {t0, 0}, live::soaks_of(events), t0 + seconds(210));
  ASSERT_TRUE(eta);
  EXPECT_NEAR(*eta, 70.0 + 8 * 10.0, 1e-9);
}

TEST(LiveEta, UnknownWhileTheFirstSoakGoesOn) {
  const auto steps = two_set_points(8);
  const std::vector<store::Event> events{{at(0), "chamber", "set point 25 degC"}};
  EXPECT_FALSE(live::remaining_s(steps, 0, {t0, 0}, live::soaks_of(events), t0 + seconds(50)));
}

TEST(LiveEta, AResumedRunIsPacedFromItsResume) {
  std::vector<calibration::Step> steps(10);
  const std::vector<store::Event> events{{at(3600), "resumed", "from step 5 of 10"}};
  const live::PaceStart from = live::pace_start(t0, events);
  EXPECT_EQ(from.steps_done, 4);
  // An hour stopped does not count: 2 steps in the 20 s since the resume.
  const auto eta = live::remaining_s(steps, 6, from, {}, t0 + seconds(3620));
  ASSERT_TRUE(eta);
  EXPECT_NEAR(*eta, 4 * 10.0, 1e-9);
}

// A run as a viewer reads it while the station measures, from a database opened read-only.
TEST(LiveRunView, ARunningRunsStepAndProgress) {
  const std::string path = testing::scratch_path("live-view.db");
  const std::string plan =
      "title = \"Four positions\"\n[sequence]\nunit = \"U<1>\"\npositions_deg = [0, 90, 180, "
      "270]\nsamples = 2\nruns = 2\n";
  // The station's process holds the run's lease while it measures: the run shows running.
  store::Store station(path);
  {
    store::Store& db = station;
    store::RunRecord r;
    r.unit = "U<1>";
    r.plan_file = "plan.toml";
    r.plan_text = plan;
    r.planned_readings = 16;
    r.started_utc = store::utc_now();
    const long id = db.create_run(r);
    db.acquire_lease("run:1", id);
    std::vector<store::Reading> step0(2);
    for (long i = 0; i < 2; ++i) {
      step0[i].direction = model::Direction::forward;
      step0[i].mounting = model::Mounting::output_axis_along_head;
      step0[i].sample = i;
      step0[i].output_V = 1e-4 * (1.0 + 0.1 * i);
      step0[i].time_utc = store::utc_now();
    }
    db.add_readings(id, step0);
  }
  const store::Store db(path, store::Access::read_only);
  EXPECT_TRUE(db.read_only());
  const calibration::Catalogue catalogue(ACCELCAL_SOURCE_DIR "/catalogue");
  const auto j = live::run_state_json(db, 1, catalogue);
  ASSERT_TRUE(j);
  EXPECT_EQ((*j)["unit"], "U<1>");
  EXPECT_EQ((*j)["readings"], 2);
  EXPECT_EQ((*j)["progress"]["steps_done"], 1);
  EXPECT_EQ((*j)["progress"]["steps_planned"], 8);
  EXPECT_EQ((*j)["progress"]["current"]["step"], 2);
  EXPECT_EQ((*j)["progress"]["current"]["angle_deg"], 90.0);
  EXPECT_EQ((*j)["last_readings"].size(), 2u);
  EXPECT_FALSE(live::run_state_json(db, 2, catalogue));
  // Nothing complete to fit yet: said, not thrown.
  const auto results = live::run_results_json(db, *db.run(1), catalogue);
  EXPECT_TRUE(results["preliminary"].get<bool>());
  EXPECT_TRUE(results.contains("error"));
}

TEST(ServeOptions, OtherHostsOnlyWithAToken) {
  EXPECT_TRUE(serve::is_loopback("127.0.0.1"));
  EXPECT_TRUE(serve::is_loopback("127.1.2.3"));
  EXPECT_TRUE(serve::is_loopback("::1"));
  EXPECT_TRUE(serve::is_loopback("localhost"));
  EXPECT_FALSE(serve::is_loopback("0.0.0.0"));
  EXPECT_FALSE(serve::is_loopback("192.168.1.20"));
  EXPECT_FALSE(serve::is_loopback("128.0.0.1"));
  serve::ServeOptions o;
  EXPECT_NO_THROW(o.validate());
  o.bind = "0.0.0.0";
  EXPECT_THROW(o.validate(), Error);
  o.token = "short";
  EXPECT_THROW(o.validate(), Error);
  o.token = "0123456789abcdef0123";
  EXPECT_NO_THROW(o.validate());
  o.token = "0123456789abcdef 0123";
  EXPECT_THROW(o.validate(), Error);
  o.token = "0123456789abcdef0123";
  o.port = 70000;
  EXPECT_THROW(o.validate(), Error);
}

// Issue 39: any Host was answered, so a page of another site whose name was rebound to
// 127.0.0.1 could read the run database from the station's browser.
TEST(ServeOptions, OnlyItsOwnHostNames) {
  serve::ServeOptions o;
  for (const char* h : {"127.0.0.1:8080", "localhost", "LOCALHOST:8080", "localhost.:80",
                        "[::1]:8080", "127.0.0.2", ""}) {
    EXPECT_TRUE(serve::host_allowed(h, o)) << h;
  }
  for (const char* h : {"evil.example", "evil.example:8080", "127.0.0.1.evil.example",
                        "192.168.1.20:8080", "localhost.evil.example"}) {
    EXPECT_FALSE(serve::host_allowed(h, o)) << h;
  }
  o.bind = "192.168.1.20";
  o.allowed_hosts = {"Lab-PC", "lab-pc.example.org"};
  EXPECT_TRUE(serve::host_allowed("192.168.1.20:8080", o));
  EXPECT_TRUE(serve::host_allowed("lab-pc:8080", o));
  EXPECT_TRUE(serve::host_allowed("LAB-PC.example.org", o));
  EXPECT_FALSE(serve::host_allowed("evil.example", o));
}

}  // namespace
}  // namespace accelcal
