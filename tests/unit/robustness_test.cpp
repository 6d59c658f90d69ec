// Bad input never crashes: every parser, fed mutated and random inputs, either succeeds or
// throws accelcal::Error (no other exception, no crash). Bounded: a fixed number of inputs each.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include "accelcal/core/error.hpp"
#include "accelcal/io/tumble_data.hpp"
#include "accelcal/station/station_file.hpp"
#include "accelcal/uncertainty/expression.hpp"
#include "accelcal/uncertainty/model_file.hpp"
#include "accelcal/uncertainty/propagation.hpp"

namespace accelcal {
namespace {

// Mutates a seed text: replace, insert, delete or duplicate a few characters, drawn from the
// text's own alphabet and a set of troublesome ones.
std::string mutate(const std::string& seed, std::mt19937_64& rng) {
  static const std::string extra = ",\"\n\r\t#[]{}=.-+eE0123456789nNaAiIfF\\\x01\xff";
  std::string s = seed;
  std::uniform_int_distribution<int> edits(1, 6);
  const int n = edits(rng);
  for (int k = 0; k < n; ++k) {
    if (s.empty()) s = "x";
    std::uniform_int_distribution<std::size_t> at(0, s.size() - 1);
    std::uniform_int_distribution<std::size_t> pick(0, extra.size() - 1);
    const char c = extra[pick(rng)];
    switch (rng() % 4) {
      case 0:
        s[at(rng)] = c;
        break;
      case 1:
        s.insert(at(rng), 1, c);
        break;
      case 2:
        s.erase(at(rng), 1);
        break;
      default: {
        const std::size_t a = at(rng);
        s.insert(a, s.substr(a, 8));
      }
    }
  }
  return s;
}

template <class F>
void survives(const std::string& seed, int count, F&& parse) {
  std::mt19937_64 rng(2026);
  int rejected = 0;
  for (int i = 0; i < count; ++i) {
    const std::string input = mutate(seed, rng);
    try {
      parse(input);
    } catch (const Error&) {
      ++rejected;
    } catch (const std::exception& e) {
      FAIL() << "not an accelcal::Error (" << e.what() << ") for input:\n" << input;
    }
  }
  EXPECT_GT(rejected, 0);  // the mutations do reach the error paths
}

TEST(Robustness, TumbleCsv) {
  const std::string wide =
      "unit,run,E0_mV,E90_mV,E180_mV,E270_mV,K1_paper_mA_per_g\n001,1,0.0601,99.9047,-0.1018,"
      "-99.9304,0.199843\n001,2,0.0547,99.8993,-0.1104,-99.9394,0.199846\n";
  const std::string long_form =
      "unit,run,angle_deg,output_V,temperature_C,direction\nA,1,0,0.001,23,forward\n"
      "A,1,90,0.1,23,forward\nA,1,180,-0.001,23,reverse\nA,1,270,-0.1,23,reverse\n";
  for (const auto& seed : {wide, long_form}) {
    survives(seed, 3000, [](const std::string& text) {
      std::istringstream in(text);
      io::read_tumble_csv(in, "fuzz.csv");
    });
  }
}

TEST(Robustness, Equations) {
  survives("(cos(t0)*(E90 - E270) - sin(t0)*(E180 - E0)) / (2*g*R) + x^2 - -atan2(a, b)", 5000,
           [](const std::string& text) {
             const auto e = uncertainty::Expression::parse(text);
             std::vector<double> x(e.names().size(), 0.5);
             e.evaluate<double>(std::span<const double>(x));
           });
}

TEST(Robustness, ModelFiles) {
  const std::string seed =
      "title = \"t\"\ncoverage = 0.95\n[[output]]\nname = \"y\"\nequation = \"a * b + c\"\n"
      "[input.a]\nvalue = 1\ndistribution = \"rectangular\"\nhalf_width = 0.1\n"
      "[input.b]\nvalue = 2\n[[input.b.component]]\nname = \"k\"\nstd_uncertainty = 0.1\ndof = 4\n"
      "[input.c]\nsamples = [1.0, 2.0, 3.0]\n[[correlation]]\ninputs = [\"a\", \"c\"]\n"
      "coefficient = 0.3\n";
  survives(seed, 3000, [](const std::string& text) {
    const auto m = uncertainty::parse_model_file(text, "fuzz.toml");
    uncertainty::propagate(m.inputs, m.correlations, m.function(), m.output_names(),
                           m.output_units(), m.options);
  });
}

// A TOML text nested 40 000 levels deep (80 KB) overflowed the stack inside the TOML library
// (SIGSEGV in run, budget and sim-server): now refused, with the line, before it is parsed.
TEST(Robustness, DeepTomlIsRefusedBeforeParsing) {
  std::string dotted = "title = \"t\"\n";
  for (int i = 0; i < 40000; ++i) dotted += "a.";
  dotted += "b = 1\n";
  std::string arrays = "x = ";
  arrays += std::string(40000, '[') + std::string(40000, ']') + "\n";
  std::string inline_tables = "y = ";
  for (int i = 0; i < 40000; ++i) inline_tables += "{a = ";
  inline_tables += "1" + std::string(40000, '}') + "\n";
  for (const std::string& text : {dotted, arrays, inline_tables}) {
    try {
      uncertainty::parse_model_file(text, "deep.toml");
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("nested deeper than 64 levels"), std::string::npos)
          << e.what();
      ASSERT_TRUE(e.where());
      EXPECT_EQ(e.where()->file, "deep.toml");
      EXPECT_GE(e.where()->line, 1u);
    }
    EXPECT_THROW(station::parse_station_file(text, "deep-station.toml"), Error);
  }
  // Nesting a file may have is not refused for it: a dotted key of 60 levels parses.
  std::string fine = "[dmm]\n";
  for (int i = 0; i < 60; ++i) fine += "k.";
  fine += "z = 1\n";
  try {
    station::parse_station_file(fine, "fine.toml");
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find("nested deeper"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace accelcal
