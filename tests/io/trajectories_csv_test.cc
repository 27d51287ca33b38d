// trajectories.csv and metrics.json's "crowd" object, from hand-made records.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tauwalk/eval/crowd_measures.h"
#include "tauwalk/io/metrics_json.h"
#include "tauwalk/io/trajectories_csv.h"

namespace tauwalk::io {
namespace {

record::ActorRecord Walker(const std::string& name, double t0, Vec2 from, Vec2 to) {
  record::ActorRecord a;
  a.name = name;
  const double length = (to - from).norm();
  a.root = {record::RootKey{t0, from, 0.0, 1.0}, record::RootKey{t0 + length, to, 0.0, 0.0}};
  a.time_s = t0 + length;
  return a;
}

record::RunRecord TwoWalkers() {
  record::RunRecord run;
  run.actors = {Walker("first", 0.0, {0, 0}, {0.2, 0}), Walker("second", 0.1, {-1, 1}, {-0.9, 1})};
  return run;
}

TEST(TrajectoriesCsv, OneRowPerActorAndSampleWhileItIsThere) {
  EXPECT_EQ(TrajectoriesToCsv(TwoWalkers(), 10.0),
            "t,id,x,z,vx,vz\n"
            "0.000000,first,0.000,0.000,1.000,0.000\n"
            "0.100000,first,0.100,0.000,1.000,0.000\n"
            "0.100000,second,-1.000,1.000,1.000,0.000\n"
            "0.200000,first,0.200,0.000,0.000,0.000\n"
            "0.200000,second,-0.900,1.000,0.000,0.000\n");
}

TEST(TrajectoriesCsv, SameRunSameBytes) {
  EXPECT_EQ(TrajectoriesToCsv(TwoWalkers(), 10.0), TrajectoriesToCsv(TwoWalkers(), 10.0));
  record::RunRecord none;
  EXPECT_EQ(TrajectoriesToCsv(none, 10.0), "t,id,x,z,vx,vz\n");
}

TEST(MetricsJson, CrowdObjectOnlyWhenMeasured) {
  const eval::RunMetrics metrics;
  EXPECT_EQ(nlohmann::json::parse(MetricsToJson(metrics)).count("crowd"), 0u);
  scene::Measurements m;
  m.lines.push_back({"door", Vec2(0.1, -1), Vec2(0.1, 1)});
  m.areas.push_back({"front", Vec2(0, 0), Vec2(1, 1)});
  const eval::CrowdMeasures crowd = eval::MeasureCrowd(TwoWalkers(), m);
  const nlohmann::json json = nlohmann::json::parse(MetricsToJson(metrics, {}, nullptr, &crowd));
  const nlohmann::json& c = json.at("crowd");
  EXPECT_EQ(c.at("sample_rate_hz"), 10.0);
  EXPECT_EQ(c.at("steady_share"), 0.8);
  ASSERT_EQ(c.at("lines").size(), 1u);
  EXPECT_EQ(c["lines"][0].at("id"), "door");
  EXPECT_EQ(c["lines"][0].at("crossings"), 1);
  EXPECT_NEAR(c["lines"][0].at("first_s").get<double>(), 0.1, 1e-6);
  EXPECT_TRUE(c["lines"][0].at("flow_per_s").is_null());  // One crossing is no flow.
  ASSERT_EQ(c.at("areas").size(), 1u);
  for (const char* kind : {"classic", "voronoi"}) {
    for (const char* key : {"density_per_m2", "speed_mps", "specific_flow_per_m_s"}) {
      EXPECT_TRUE(c["areas"][0].at(kind).contains(key)) << kind << " " << key;
    }
  }
}

}  // namespace
}  // namespace tauwalk::io
